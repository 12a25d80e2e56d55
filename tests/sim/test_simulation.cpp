// The time loop of sim::Simulation, in-process, with stages that record what they are asked to
// do: the slots run in the order of thesis Algorithm 5/7 whatever the order the stages were added
// in; outputs see the last step; a signal finishes the step (every slot), then ends the run with
// 128 + the signal; a failing step calls every stage's fail() and propagates.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/log.hpp"
#include "sim/simulation.hpp"

namespace riley::sim {
namespace {

struct Event {
  std::string stage;
  std::string call;  // start, step, finish, fail
  long step;
  bool last;
  bool interrupted;
  bool operator==(const Event&) const = default;
};

class RecordingStage final : public Stage {
 public:
  RecordingStage(std::string name, std::vector<Event>& log) : name_(std::move(name)), log_(log) {}
  std::string_view phase() const override { return name_; }
  void start(const StepState& s) override { record("start", s); }
  void step(const StepState& s) override {
    record("step", s);
    if (s.step == raise_at_step) std::raise(signal_to_raise);
    if (s.step == fail_at_step) throw core::SolverError("diverged");
  }
  void finish(const StepState& s) override { record("finish", s); }
  void fail(const StepState& s) override { record("fail", s); }

  long raise_at_step = -1;
  int signal_to_raise = SIGINT;
  long fail_at_step = -1;

 private:
  void record(const char* call, const StepState& s) {
    log_.push_back({name_, call, s.step, s.last, s.interrupted});
  }
  std::string name_;
  std::vector<Event>& log_;
};

RunContext quiet_context() {
  RunContext context;
  context.output_directory = std::filesystem::temp_directory_path() / "riley_test_simulation";
  context.quiet = true;
  return context;
}

// Stages added out of order: the loop runs them by slot.
struct FourStages {
  explicit FourStages(long steps)
      : sim(TimeLine{0.0, 1.0, 1.0 / static_cast<double>(steps), steps}, quiet_context()) {
    outputs = &sim.add<RecordingStage>(Slot::outputs, "outputs", log);
    particles = &sim.add<RecordingStage>(Slot::particles, "particles", log);
    fluid = &sim.add<RecordingStage>(Slot::fluid, "fluid", log);
    recovery = &sim.add<RecordingStage>(Slot::recovery, "recovery", log);
  }
  std::vector<Event> log;
  Simulation sim;
  RecordingStage *outputs, *particles, *fluid, *recovery;
};

TEST(Simulation, SlotsRunInTheOrderOfTheCoupledAlgorithm) {
  core::set_verbosity(core::Verbosity::quiet);
  FourStages run(2);
  EXPECT_EQ(run.sim.run(), 0);
  const std::vector<std::string> order{"fluid", "recovery", "particles", "outputs"};
  std::vector<Event> expected;
  for (const std::string& s : order) expected.push_back({s, "start", 0, false, false});
  for (long n = 1; n <= 2; ++n) {
    for (const std::string& s : order) {
      // Only the outputs see that step 2 is the last.
      expected.push_back({s, "step", n, s == "outputs" && n == 2, false});
    }
  }
  for (const std::string& s : order) expected.push_back({s, "finish", 2, true, false});
  EXPECT_EQ(run.log, expected);
  // Each stage's time is counted in its phase, in the summary's phase timers.
  const auto stages = run.sim.stages();
  ASSERT_EQ(stages.size(), 4u);
  EXPECT_EQ(stages[0].first, Slot::fluid);
  EXPECT_EQ(stages[3].first, Slot::outputs);
}

class SignalDuringAStep : public testing::TestWithParam<int> {};

TEST_P(SignalDuringAStep, FinishesTheStepThenStopsWith128PlusTheSignal) {
  core::set_verbosity(core::Verbosity::quiet);
  FourStages run(10);
  run.particles->raise_at_step = 3;
  run.particles->signal_to_raise = GetParam();
  EXPECT_EQ(run.sim.run(), 128 + GetParam());
  // Step 3 is finished by every slot, the outputs see it as the last, then finish(); no step 4.
  std::vector<Event> tail(run.log.end() - 8, run.log.end());
  const std::vector<Event> expected{
      {"fluid", "step", 3, false, false},     {"recovery", "step", 3, false, false},
      {"particles", "step", 3, false, false}, {"outputs", "step", 3, true, true},
      {"fluid", "finish", 3, true, true},     {"recovery", "finish", 3, true, true},
      {"particles", "finish", 3, true, true}, {"outputs", "finish", 3, true, true}};
  EXPECT_EQ(tail, expected);
  // The run put the previous handlers back and a new run starts without the old signal.
  FourStages next(2);
  EXPECT_EQ(next.sim.run(), 0);
  EXPECT_FALSE(core::interrupt_requested());
}

INSTANTIATE_TEST_SUITE_P(CtrlCAndTerm, SignalDuringAStep, testing::Values(SIGINT, SIGTERM));

TEST(Simulation, AFailedStepCallsEveryFailAndPropagates) {
  core::set_verbosity(core::Verbosity::quiet);
  FourStages run(5);
  run.fluid->fail_at_step = 2;
  EXPECT_THROW(run.sim.run(), core::SolverError);
  // Step 2 stopped in the fluid slot: no later slot ran it, every stage was told, none finished.
  std::vector<Event> tail(run.log.end() - 5, run.log.end());
  const std::vector<Event> expected{{"fluid", "step", 2, false, false},
                                    {"outputs", "fail", 2, false, false},
                                    {"particles", "fail", 2, false, false},
                                    {"fluid", "fail", 2, false, false},
                                    {"recovery", "fail", 2, false, false}};
  // fail() is called in slot order.
  std::vector<Event> in_slot_order{expected[0], expected[3], expected[4], expected[2], expected[1]};
  EXPECT_EQ(tail, in_slot_order);
}

TEST(TimeLine, TimesAreThoseOfTheParticleEngine) {
  // t_n = start + n Δt (not a running sum): the loop and the integrator agree to the bit.
  const TimeLine line{0.1, 1.0, 0.003, 300};
  EXPECT_EQ(line.time_of(0), 0.1);
  EXPECT_EQ(line.time_of(7), 0.1 + 7.0 * 0.003);
  const TimeLine steady{2.0, 2.0, 0.0, 1, true};
  EXPECT_EQ(steady.time_of(1), 2.0);
}

}  // namespace
}  // namespace riley::sim
