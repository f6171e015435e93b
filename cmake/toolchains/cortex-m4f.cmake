# Cortex-M4F with the single-precision FPU (FPv4-SP-D16), hard-float calling convention:
# floats run in hardware, doubles in software (libgcc's soft-float routines).
# Usage: cmake -DCMAKE_TOOLCHAIN_FILE=<repo>/cmake/toolchains/cortex-m4f.cmake
set(SCARA_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
