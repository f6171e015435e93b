// Runs the real scara_plan binary (SCARA_PLAN_EXE) with arguments and collects its exit code
// and output (stdout and stderr together); writes scenario text to a temporary file.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

namespace cli_run {

struct CliRun {
  int exit_code;
  std::string out;
};

inline CliRun run(const std::string& args) {
  const std::string cmd = std::string(SCARA_PLAN_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  CliRun r{-1, ""};
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = pclose(p);
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

/// A bad-input case: `from` replaced by `to` in a good file must give exit 2 naming
/// `expect_key` at line `expect_line` (0: any line).
struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  const char* expect_key;
  int expect_line;
};

/// The reference case (scara_plan without arguments) as a scenario file.
inline const char* const kReferenceScenario = R"(robot:
  link_lengths: [0.35, 0.25]
  link_radii: [0.0, 0.0]
  joint_limits_deg: [[-120, 120], [-120, 120]]
grid:
  step_deg: 6.0
obstacles:
  - {x: 0.35, y: 0.40, radius: 0.08}
  - {x: 0.20, y: -0.42, radius: 0.06}
start_deg: [-117, -117]
goal_deg: [117, 117]
)";

/// `text` with the first occurrence of `from` replaced by `to` (a test failure when absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

}  // namespace cli_run
