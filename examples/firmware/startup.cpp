// Start-up code of the example firmware: the vector table, the reset handler (FPU on, .data
// copied, .bss zeroed, static constructors, main) and the board functions of board.hpp.
#include <cstdint>
#include <cstring>

#include "board.hpp"

extern "C" {
extern std::uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end;
extern std::uint32_t __stack_limit, __stack_top;
extern void (*__preinit_array_start[])(), (*__preinit_array_end[])();
extern void (*__init_array_start[])(), (*__init_array_end[])();
int main();
void Reset_Handler();
void Default_Handler();
}

namespace {
volatile std::uint32_t& reg(std::uint32_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }
constexpr std::uint32_t kCpacr = 0xE000ED88u;
constexpr std::uint32_t kSystCsr = 0xE000E010u, kSystRvr = 0xE000E014u, kSystCvr = 0xE000E018u;
constexpr std::uint32_t kStackPattern = 0x5AC3A55Cu;

// ARM semihosting: operation in r0, argument in r1, "bkpt 0xab" on M-profile cores.
std::uint32_t semihost(std::uint32_t op, const void* arg) {
  register std::uint32_t r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
}  // namespace

extern "C" void Reset_Handler() {
  // Full access to CP10 and CP11 (the FPU) before any floating-point instruction runs.
  reg(kCpacr) |= 0xFu << 20;
  __asm__ volatile("dsb\n isb" ::: "memory");
  std::uint32_t* src = &__data_load;
  for (std::uint32_t* dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  for (auto f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (auto f = __init_array_start; f < __init_array_end; ++f) (*f)();
  board::exit(main() == 0);
}

extern "C" void Default_Handler() {
  board::write("fault: unexpected exception\n");
  board::exit(false);
}

// The vector table: initial stack pointer, reset, and every system exception to
// Default_Handler (the firmware enables no interrupt).
__attribute__((section(".vectors"), used)) void (*const g_vectors[16])() = {
    reinterpret_cast<void (*)()>(&__stack_top), Reset_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, nullptr, nullptr, nullptr, nullptr,
    Default_Handler, Default_Handler, nullptr, Default_Handler, Default_Handler};

namespace board {

void write(const char* s) { semihost(0x04, s); }  // SYS_WRITE0

void exit(bool ok) {
  // SYS_EXIT with ADP_Stopped_ApplicationExit (QEMU: status 0) or ADP_Stopped_RunTimeErrorUnknown.
  semihost(0x18, reinterpret_cast<const void*>(ok ? 0x20026u : 0x20023u));
  for (;;) {
  }
}

void startTicks() {
  reg(kSystCsr) = 0;
  reg(kSystRvr) = 0x00FFFFFFu;
  reg(kSystCvr) = 0;
  reg(kSystCsr) = 0x5;  // enabled, processor clock, no interrupt
}

std::uint32_t ticks() { return (0x00FFFFFFu - reg(kSystCvr)) & 0x00FFFFFFu; }

__attribute__((noinline)) void paintStack() {
  std::uint32_t here;
  __asm__ volatile("mov %0, sp" : "=r"(here));
  // Leave 64 bytes below this frame alone: this function's own registers live there.
  for (std::uint32_t* p = &__stack_limit; p < reinterpret_cast<std::uint32_t*>(here - 64); ++p) *p = kStackPattern;
}

std::size_t stackUsed() {
  const std::uint32_t* p = &__stack_limit;
  while (p < &__stack_top && *p == kStackPattern) ++p;
  return static_cast<std::size_t>(reinterpret_cast<const char*>(&__stack_top) - reinterpret_cast<const char*>(p));
}

std::uintptr_t stackTop() { return reinterpret_cast<std::uintptr_t>(&__stack_top); }

}  // namespace board

// Static objects are never destroyed (main does not return to a caller that would run their
// destructors), so their registration is dropped.
extern "C" {
void* __dso_handle = nullptr;
int __cxa_atexit(void (*)(void*), void*, void*) { return 0; }
}

// No heap: newlib's allocator asks _sbrk for memory, and the planner must never get there.
extern "C" void* _sbrk(std::ptrdiff_t) {
  board::write("fault: heap requested (_sbrk)\n");
  board::exit(false);
}
