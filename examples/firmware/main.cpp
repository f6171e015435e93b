// Example firmware: plans the reference case with the RAM-budget planner (Planner<1600, 8>
// and a PathResult of kReferencePathCells cells, about 28 KiB together) and then every
// scenario of scenarios_data.hpp with a planner sized for the largest, and prints per plan one
// line the host test compares with the CLI's answers (test/firmware/compare_with_host.py):
//   plan NAME status STATUS cost_bits HEX cells N ID ... reachable R ticks T
// cost_bits is the IEEE-754 bit pattern of the cost in degrees (exact, no printf needed);
// ticks counts 40 ns SysTick periods, under QEMU -icount shift=0 instructions / 40.
// The reference plan also reports the deepest stack plan() used (painted stack).
#include <cstdint>
#include <cstring>

#include "board.hpp"
#include "scara_planner/planner.hpp"
#include "scenarios_data.hpp"

namespace sp = scara_planner;

namespace {
constexpr std::size_t kReferencePathCells = 128;

sp::Planner<1600, 8> g_reference_planner;
sp::PathResult<kReferencePathCells> g_reference_path;
sp::Planner<firmware_data::kMaxCells, firmware_data::kMaxObstacles> g_planner;
sp::PathResult<2048> g_path;

class Line {
 public:
  Line& text(const char* s) {
    while (*s && n_ < sizeof buf_ - 2) buf_[n_++] = *s++;
    return *this;
  }
  Line& number(std::uint64_t v) {
    char digits[24];
    int k = 0;
    do {
      digits[k++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (k > 0 && n_ < sizeof buf_ - 2) buf_[n_++] = digits[--k];
    return *this;
  }
  Line& hex(std::uint64_t v) {
    for (int shift = 60; shift >= 0 && n_ < sizeof buf_ - 2; shift -= 4)
      buf_[n_++] = "0123456789abcdef"[(v >> shift) & 0xF];
    return *this;
  }
  /// Writes the line out and starts a new one (long lines go out in pieces).
  void flush(bool newline) {
    if (newline) buf_[n_++] = '\n';
    buf_[n_] = '\0';
    board::write(buf_);
    n_ = 0;
  }
  bool nearlyFull() const { return n_ > sizeof buf_ - 32; }

 private:
  char buf_[256];
  std::size_t n_ = 0;
};

sp::PlannerConfig configOf(const firmware_data::ScenarioData& d) {
  sp::PlannerConfig cfg;
  cfg.robot.link_length = {d.link_length[0], d.link_length[1]};
  cfg.robot.link_radius = {d.link_radius[0], d.link_radius[1]};
  cfg.robot.limits = {sp::JointRange{d.limits[0], d.limits[1]}, sp::JointRange{d.limits[2], d.limits[3]}};
  cfg.step = {d.step[0], d.step[1]};
  cfg.cspace.clearance = d.clearance;
  return cfg;
}

template <typename P, typename R>
bool planAndReport(P* planner, R* path, const firmware_data::ScenarioData& d, bool measure_stack) {
  Line line;
  line.text("plan ").text(d.name).text(" status ");
  sp::Status s = planner->configure(configOf(d));
  if (s == sp::Status::kOk) s = planner->setObstacles(d.obstacles, d.obstacle_count);
  std::uint32_t ticks = 0;
  std::size_t stack = 0;
  if (s == sp::Status::kOk) {
    std::uint32_t sp_at_call;
    __asm__ volatile("mov %0, sp" : "=r"(sp_at_call));
    if (measure_stack) board::paintStack();
    board::startTicks();
    s = planner->plan(sp::JointVector(d.start[0], d.start[1]), sp::JointVector(d.goal[0], d.goal[1]), path);
    ticks = board::ticks();
    if (measure_stack) stack = board::stackUsed() - (board::stackTop() - sp_at_call);
  }
  line.text(sp::toKey(s));
  double cost_deg = s == sp::Status::kOk ? sp::radToDeg(path->cost) : 0.0;
  std::uint64_t bits;
  std::memcpy(&bits, &cost_deg, sizeof bits);
  line.text(" cost_bits ").hex(bits).text(" cells ").number(s == sp::Status::kOk ? path->cell_ids.size() : 0);
  if (s == sp::Status::kOk) {
    for (sp::CellId id : path->cell_ids) {
      if (line.nearlyFull()) line.flush(false);
      line.text(" ").number(id);
    }
  }
  line.text(" reachable ").number(path->reachable_cells).text(" ticks ").number(ticks);
  if (measure_stack) line.text(" stack_bytes ").number(stack);
  line.flush(true);
  return s != sp::Status::kCapacityExceeded && s != sp::Status::kNotConfigured;
}
}  // namespace

int main() {
  bool ok = true;
  Line head;
  head.text("firmware ").text(SCARA_FIRMWARE_CPU).text(" planner_bytes ").number(sizeof g_reference_planner)
      .text(" path_bytes ").number(sizeof g_reference_path);
  head.flush(true);
  // The reference case with the RAM-budget planner, first so that its stack is measured alone.
  ok &= planAndReport(&g_reference_planner, &g_reference_path, firmware_data::kScenarios[0], true);
  for (const firmware_data::ScenarioData& d : firmware_data::kScenarios) ok &= planAndReport(&g_planner, &g_path, d, false);
  Line done;
  done.text(ok ? "done ok" : "done failed");
  done.flush(true);
  return ok ? 0 : 1;
}
