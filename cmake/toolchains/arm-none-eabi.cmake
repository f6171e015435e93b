# Shared part of the bare-metal Arm toolchain files (cortex-m7.cmake, cortex-m4f.cmake): GNU Arm
# Embedded (arm-none-eabi-gcc, newlib), static libraries only, no exceptions or RTTI. The CPU
# file sets SCARA_ARM_CPU_FLAGS before it includes this one.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

find_program(SCARA_ARM_GCC arm-none-eabi-gcc)
find_program(SCARA_ARM_GXX arm-none-eabi-g++)
if(NOT SCARA_ARM_GCC OR NOT SCARA_ARM_GXX)
  message(FATAL_ERROR "arm-none-eabi-gcc / arm-none-eabi-g++ not found: install gcc-arm-none-eabi, "
                      "libnewlib-arm-none-eabi and libstdc++-arm-none-eabi-newlib (scripts/install_deps.sh)")
endif()
set(CMAKE_C_COMPILER ${SCARA_ARM_GCC})
set(CMAKE_CXX_COMPILER ${SCARA_ARM_GXX})
set(CMAKE_ASM_COMPILER ${SCARA_ARM_GCC})
find_program(CMAKE_OBJCOPY arm-none-eabi-objcopy)
find_program(CMAKE_SIZE arm-none-eabi-size)

# The compiler checks link a program; without a linker script that needs the nosys stubs.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CMAKE_C_FLAGS_INIT "${SCARA_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${SCARA_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${SCARA_ARM_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${SCARA_ARM_CPU_FLAGS} -Wl,--gc-sections")

# Headers and libraries of the target only; programs (the host's cmake, python) from the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
