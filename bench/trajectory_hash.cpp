// trajectory_hash: hashes of what the trajectory layer and the motion check compute, so that two
// builds can be compared bit for bit (e.g. before and after an optimisation that must not change
// any answer), as cspace_hash does for the C-space:
//
//   trajectory_hash [SCENARIO.yaml ...]   one line per scenario (none given: the reference case):
//                                         status, shortened points and checks, the exact bits of
//                                         the length and duration, the number of samples and a
//                                         hash of every bit of every sample (t, q, qd, qdd)
//   trajectory_hash --motions [SEED (7)] [N (300000)]
//                                         motionFree on N seeded random circles and straight
//                                         motions (long ones, short ones; tolerances 1e-10 and
//                                         2e-5 m): how many are free and a hash of the answers
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "scara_planner/collision.hpp"
#include "scenario_runner.hpp"

namespace {
namespace sp = scara_planner;

std::uint64_t bitsOf(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
void mix(std::uint64_t* h, std::uint64_t v) { *h = (*h ^ v) * 0x100000001b3ull; }

int motions(unsigned long seed, long n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), q(-3.5, 3.5), r(0.01, 0.15);
  const sp::Robot robot;  // MR-401-600
  long free = 0;
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (long i = 0; i < n; ++i) {
    const sp::CircleObstacle c{0.6 * u(rng), 0.6 * u(rng), r(rng)};
    const sp::JointVector a(q(rng), q(rng));
    sp::JointVector b(q(rng), q(rng));
    if (i % 3 == 0) b = a + 0.05 * sp::JointVector(u(rng), u(rng));
    const bool f = sp::motionFree(robot, c, 0.0, a, b, i % 2 ? 1e-10 : 2e-5);
    free += f ? 1 : 0;
    mix(&h, f ? 1 : 2);
  }
  std::printf("motions seed %lu: %ld of %ld free, hash %016llx\n", seed, free, n, static_cast<unsigned long long>(h));
  return 0;
}

void scenario(const sp::Scenario& s, const std::string& name) {
  const sp::RunReport r = sp::runScenario(s, sp::RunOptions{});
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const sp::TrajectoryState& x : r.samples)
    for (double v : {x.t, x.q.x(), x.q.y(), x.qd.x(), x.qd.y(), x.qdd.x(), x.qdd.y()}) mix(&h, bitsOf(v));
  std::printf("%s: %s, %zu shortened points, %zu checks, length %016llx, duration %016llx, %zu samples, hash %016llx\n",
              name.c_str(), sp::toKey(r.status), r.smoothed_path.size(), r.shortcut_stats.checks,
              static_cast<unsigned long long>(bitsOf(r.shortcut_stats.output_length)),
              static_cast<unsigned long long>(bitsOf(r.trajectory.duration())), r.samples.size(),
              static_cast<unsigned long long>(h));
}
}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--motions")
    return motions(argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 7, argc > 3 ? std::atol(argv[3]) : 300000);
  if (argc < 2) {
    scenario(sp::referenceScenario(), "reference");
    return 0;
  }
  int rc = 0;
  for (int i = 1; i < argc; ++i) {
    sp::Scenario s;
    std::string error;
    if (!sp::readScenarioFile(argv[i], &s, &error)) {
      std::fprintf(stderr, "trajectory_hash: %s\n", error.c_str());
      rc = 2;
      continue;
    }
    scenario(s, argv[i]);
  }
  return rc;
}
