// The little the example firmware needs of the board: semihosting output and exit (QEMU
// -semihosting-config enable=on,target=native), a cycle count from SysTick (under QEMU
// -icount shift=0 one instruction is one nanosecond of virtual time), and the stack paint.
#pragma once

#include <cstddef>
#include <cstdint>

namespace board {

/// Writes a NUL-terminated string to the host's stdout (SYS_WRITE0).
void write(const char* s);
/// Ends the program: QEMU exits with status 0 when ok, 1 otherwise (SYS_EXIT).
[[noreturn]] void exit(bool ok);

/// SysTick ticks of the 25 MHz processor clock (40 virtual nanoseconds each) since start(),
/// for spans under 0.67 s (the 24-bit counter).
void startTicks();
std::uint32_t ticks();
constexpr std::uint32_t kNanosecondsPerTick = 40;

/// Fills the unused part of the stack below the caller's frame with a pattern; stackUsed()
/// is then the deepest the stack has grown since, in bytes (below the painting frame).
void paintStack();
std::size_t stackUsed();
/// The address just above the stack (its initial stack pointer).
std::uintptr_t stackTop();

}  // namespace board
