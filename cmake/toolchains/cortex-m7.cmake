# Cortex-M7 with the double-precision FPU (FPv5-D16), hard-float calling convention: doubles
# run in hardware. Usage: cmake -DCMAKE_TOOLCHAIN_FILE=<repo>/cmake/toolchains/cortex-m7.cmake
set(SCARA_ARM_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
