#include "sim/run.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <thread>
#include <utility>

#include <fmt/format.h>

#include "job/cable_mesh.h"
#include "robot/slerp.h"
#include "sim/bodies.h"
#include "sim/cable_clearances.h"
#include "sim/cable_run.h"
#include "sim/motion.h"
#include "sim/step_finiteness.h"

namespace wiresim {
namespace {

// What one cable's solve moves along its path: the robot and the bodies. Every cable has its own,
// so the cables (independent of each other) can be solved on threads of their own.
struct World {
  explicit World(const Job& job) : motion(job), bodies(job) { bodies.place(motion); }
  void move_to(double time_s) {
    motion.evaluate(time_s);
    bodies.place(motion);
  }
  Motion motion;
  Bodies bodies;
};

// Collects one step over all cables; a failure anywhere stops the run.
class Runner {
 public:
  Runner(const Job& job, const StepObserver& observer)
      : job_(job), observer_(observer), motion_(job) {
    for (const CableSpec& cable : job.cables) {
      worlds_.push_back(std::make_unique<World>(job));
      cables_.push_back(std::make_unique<CableRun>(job, cable, worlds_.back()->bodies));
      node_s_.push_back(cable_node_s(cable));
    }
  }

  RunResult run() {
    const auto start = std::chrono::steady_clock::now();
    const StepPlan plan = motion_.plan();
    result_.embedded_attachments = embedded_attachments(job_, plan.times);
    planned_ = plan.num_steps() + 1;  // weigh() adds the weight and mounting steps
    const bool ok = embedded_attachments_finite() && weigh() && initialise() && move(plan);
    result_.summary.ok = ok;
    result_.summary.solve_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return std::move(result_);
  }

 private:
  // Where every attachment is at t0, and the straight cable the run starts from.
  void mount() {
    motion_.evaluate(motion_.start_time());
    for (auto& world : worlds_) world->move_to(motion_.start_time());
    mounted_.resize(cables_.size());
    straight_.resize(cables_.size());
    for (size_t c = 0; c < cables_.size(); ++c) {
      for (const AttachmentSpec& a : cables_[c]->spec().attachments) {
        mounted_[c].push_back(motion_.target(a));
      }
      cables_[c]->start_straight(mounted_[c], straight_[c]);
      // Without a robot the straight cable is where the job put it, e.g. a beam laid on a
      // cylinder (B4) that the bodies hold on its path: if it rests on them less than its
      // radius deep, contact stays on through the mounting. On a robot the straight cable is a
      // construction that passes through links, so it mounts without contact.
      const double deepest = cables_[c]->deepest_penetration();
      contact_from_start_.push_back(!job_.robot && deepest > 0.0 &&
                                    deepest < cables_[c]->spec().radius_m);
      cables_[c]->set_contact_enabled(contact_from_start_.back());
    }
  }

  // The clamp clearances go into results.json like the steps, so they too must be finite (a
  // motion time that overflowed would otherwise be written as null).
  bool embedded_attachments_finite() {
    for (const EmbeddedAttachment& e : result_.embedded_attachments) {
      for (const auto& [name, value] :
           {std::pair{"clearance", e.clearance_m}, std::pair{"time", e.time_s}}) {
        if (std::isfinite(value)) continue;
        result_.summary.failure = fmt::format(
            "before step 0: the clamp check of cable '{}', attachment '{}' gave a {} of {}, not "
            "a finite number; nothing was solved",
            e.cable, e.attachment, name, value);
        result_.embedded_attachments.clear();
        return false;
      }
    }
    return true;
  }

  // Phase 1 (weight): the straight cable, held at its attachments, takes its weight. Done first
  // because the sag it gives is the imperfection that lets the cable buckle into loops when the
  // attachments then come closer; a perfectly straight cable would stay on the unstable,
  // axially compressed branch instead.
  bool weigh() {
    mount();
    const int steps = std::max(job_.solver.weight_steps, 1);
    travel_steps_ = mounting_travels() ? std::max(job_.solver.init_steps, 1) : 0;
    ramp_steps_ = mounting_settles() ? steps : 0;
    planned_ += steps + travel_steps_ + ramp_steps_;
    for (int k = 1; k <= steps; ++k) {
      const auto setup = [&](size_t c) {
        PhaseSetup s;
        s.targets = [this, c](double, std::vector<AttachmentTarget>& out) { out = straight_[c]; };
        s.load_factor = [](double factor) { return factor; };
        return s;
      };
      if (!step(Phase::kWeight, double(k - 1) / steps, double(k) / steps, setup, 0.0)) {
        return false;
      }
    }
    return true;
  }

  // Phase 2 (init, thesis 6.2.2 wiring initialisation): the attachments travel from the straight
  // cable to their mounted pose at t0 without contact (the straight cable may pass through links
  // and the floor); then contact is switched on with its penalty ramped from zero, so whatever
  // still overlaps a body is pushed out to the nearest surface gradually.
  bool initialise() {
    for (auto& cable : cables_) cable->reset_history();
    const int steps = travel_steps_;
    for (int k = 1; k <= steps; ++k) {
      const auto setup = [&](size_t c) {
        PhaseSetup s;
        // Progress runs over [0, 1/2] here (the contact ramp is the second half).
        s.targets = [this, c](double progress, std::vector<AttachmentTarget>& out) {
          const double tau = 2.0 * progress;
          for (size_t i = 0; i < out.size(); ++i) {
            const AttachmentTarget& from = straight_[c][i];
            const AttachmentTarget& to = mounted_[c][i];
            out[i].p_W = (1.0 - tau) * from.p_W + tau * to.p_W;
            out[i].tangent_W.reset();
            if (to.tangent_W) out[i].tangent_W = slerp(*from.tangent_W, *to.tangent_W, tau);
          }
        };
        return s;
      };
      if (!step(Phase::kInit, 0.5 * (k - 1) / steps, 0.5 * k / steps, setup, 0.0)) return false;
    }
    // The clamps grip the mounted cross-sections (so the mounted cable is twist-free); their
    // `roll` pre-twists it over the contact ramp.
    for (size_t c = 0; c < cables_.size(); ++c) {
      cables_[c]->grip(mounted_[c]);
      cables_[c]->set_contact_enabled(true);
      cables_[c]->reset_history();
    }
    const int ramp = ramp_steps_;
    for (int k = 1; k <= ramp; ++k) {
      const auto setup = [&](size_t c) {
        PhaseSetup s;
        s.targets = [this, c](double, std::vector<AttachmentTarget>& out) { out = mounted_[c]; };
        s.roll_fraction = [](double tau) { return 2.0 * tau - 1.0; };
        s.sliding = true;  // mounted: the cable settles through its guides and rings
        if (!contact_from_start_[c]) {
          s.penalty_scale = [](double tau) { return std::max(2.0 * tau - 1.0, 1e-6); };
        }
        return s;
      };
      if (!step(Phase::kInit, 0.5 + 0.5 * (k - 1) / ramp, 0.5 + 0.5 * k / ramp, setup, 0.0)) {
        return false;
      }
    }
    return true;
  }

  // Whether an attachment must travel from the straight cable to its mounted pose. A cable laid
  // out as mounted (a cantilever from its lone clamp) has nothing to travel, and the init phase's
  // travel steps would each re-solve the weighted state (issue "Performance at scale").
  [[nodiscard]] bool mounting_travels() const {
    for (size_t c = 0; c < cables_.size(); ++c) {
      for (size_t i = 0; i < mounted_[c].size(); ++i) {
        const AttachmentTarget& from = straight_[c][i];
        const AttachmentTarget& to = mounted_[c][i];
        if (from.p_W != to.p_W || from.tangent_W.has_value() != to.tangent_W.has_value() ||
            (to.tangent_W && *from.tangent_W != *to.tangent_W)) {
          return true;
        }
      }
    }
    return false;
  }

  // Whether the mounted cable has anything to settle once the clamps grip it: contact switched
  // on (bodies to be pushed out of, or to rest on), a clamp's pre-twist to apply, or a guide,
  // ring or retraction device to slide through. Without any of these the ramp's steps would only
  // re-solve the state they start from.
  [[nodiscard]] bool mounting_settles() const {
    for (size_t c = 0; c < cables_.size(); ++c) {
      if (cables_[c]->has_contact_bodies()) return true;
      for (const AttachmentSpec& a : cables_[c]->spec().attachments) {
        if (a.roll_rad != 0.0 || is_sliding(a.kind)) return true;
      }
    }
    return false;
  }

  // Phase 3: the robot moves; attachments and bodies follow their links.
  bool move(const StepPlan& plan) {
    for (auto& cable : cables_) cable->reset_history();
    // The mounted, weighted state at t0.
    if (!record(Phase::kMotion, 1.0, plan.times.front(), {})) return false;
    for (int k = 1; k <= plan.num_steps(); ++k) {
      const auto setup = [&](size_t c) {
        PhaseSetup s;
        World& world = *worlds_[c];
        s.move_world = [&world](double t) { world.move_to(t); };
        s.roll_fraction = [](double) { return 1.0; };
        s.sliding = true;
        s.targets = [this, c, &world](double, std::vector<AttachmentTarget>& out) {
          const std::vector<AttachmentSpec>& specs = cables_[c]->spec().attachments;
          for (size_t i = 0; i < out.size(); ++i) out[i] = world.motion.target(specs[i]);
        };
        return s;
      };
      if (!step(Phase::kMotion, plan.times[k - 1], plan.times[k], setup, plan.times[k])) {
        return false;
      }
    }
    return true;
  }

  // Advances every cable over [from, to]: cable 0 on this thread, each other one on a thread of
  // its own (they share nothing; the result does not depend on the threads).
  template <typename MakeSetup>
  bool step(Phase phase, double from, double to, const MakeSetup& make_setup, double time_s) {
    std::vector<PhaseSetup> setups;
    for (size_t c = 0; c < cables_.size(); ++c) setups.push_back(make_setup(c));
    std::vector<StepOutcome> outcomes(cables_.size());
    std::vector<CableStepResult> snapshots(cables_.size());
    std::vector<std::exception_ptr> errors(cables_.size());
    // Each cable's snapshot (its reactions, contact samples and clearances) is taken on its own
    // thread too: it costs as much as the solve of an easy step.
    const auto advance = [&](size_t c) {
      try {
        outcomes[c] = cables_[c]->advance(from, to, setups[c]);
        if (outcomes[c].converged) snapshots[c] = cables_[c]->snapshot(outcomes[c]);
      } catch (...) {
        errors[c] = std::current_exception();
      }
    };
    {
      std::vector<std::jthread> others;
      for (size_t c = 1; c < cables_.size(); ++c) others.emplace_back(advance, c);
      advance(0);
    }
    for (const std::exception_ptr& error : errors) {
      if (error) std::rethrow_exception(error);
    }
    for (size_t c = 0; c < cables_.size(); ++c) {
      const StepOutcome& outcome = outcomes[c];
      if (!outcome.converged) {
        const int index = static_cast<int>(result_.steps.size());
        result_.summary.failure = fmt::format(
            "step {} ({} phase, {}): cable '{}' did not converge after {} cutbacks and {} Newton "
            "iterations (reached {:.6g} of [{:.6g}, {:.6g}]; last Newton attempt: {} after {} "
            "iterations)",
            index, phase_name(phase),
            phase == Phase::kMotion ? fmt::format("t = {:.4f} s", to)
                                    : fmt::format("progress {:.3f}", to),
            cables_[c]->spec().name, outcome.cutbacks, outcome.iterations, outcome.reached, from,
            to, describe(outcome.last.outcome), outcome.last.iterations);
        // The work spent on the failed step counts: a run that fails after minutes of cutbacks
        // must not report that it did nothing.
        for (const StepOutcome& spent : outcomes)
          result_.summary.newton_iterations += spent.iterations;
        return false;
      }
    }
    return record(phase, to, time_s, outcomes, std::move(snapshots));
  }

  // Keeps the converged step, unless a number in it is not finite: then the step counts as
  // failed (summary.failure names the step and the quantity) and false is returned.
  // snapshots: each cable's CableRun::snapshot() of this step when the caller took them (one per
  // cable), else empty and they are taken here.
  bool record(Phase phase, double progress, double time_s, const std::vector<StepOutcome>& outcomes,
              std::vector<CableStepResult> snapshots = {}) {
    StepResult step;
    step.index = static_cast<int>(result_.steps.size());
    step.phase = phase;
    step.phase_progress = phase == Phase::kMotion ? 1.0 : progress;  // motion: 1 (documented)
    step.time_s = phase == Phase::kMotion ? time_s : motion_.start_time();
    if (phase == Phase::kMotion) motion_.evaluate(time_s);
    step.joints = motion_.joints_in_job_units();
    bool unstable = false;
    bool critical = false;
    int bifurcations = 0;
    for (size_t c = 0; c < cables_.size(); ++c) {
      const StepOutcome outcome = c < outcomes.size() ? outcomes[c] : StepOutcome{};
      CableStepResult cable = snapshots.size() == cables_.size() ? std::move(snapshots[c])
                                                                 : cables_[c]->snapshot(outcome);
      if (outcomes.empty()) cable.negative_eigenvalues = 0;
      step.iterations += cable.iterations;
      step.cutbacks += cable.cutbacks;
      step.augmentations += cable.augmentations;
      step.snap_throughs += cable.snap_throughs;
      unstable = unstable || cable.negative_eigenvalues > 0;
      critical = critical || cable.indefinite_iterations > 0;
      bifurcations += cable.bifurcations;
      step.cables.push_back(std::move(cable));
    }
    if (const std::optional<NonFiniteValue> bad = first_non_finite(step)) {
      result_.summary.failure = fmt::format(
          "step {} ({} phase, {}): {}{} is {}, not a finite number; the step is not kept",
          step.index, phase_name(phase),
          phase == Phase::kMotion ? fmt::format("t = {:.4f} s", time_s)
                                  : fmt::format("progress {:.3f}", progress),
          bad->cable >= 0 ? fmt::format("cable '{}' ", cables_[bad->cable]->spec().name) : "",
          bad->location, bad->value);
      return false;
    }
    // Detection only, on the converged (and finite) centre lines: the cables were solved alone.
    step.cable_clearances = cable_clearances(job_, node_s_, step.cables);
    RunSummary& s = result_.summary;
    ++s.steps;
    s.newton_iterations += step.iterations;
    s.cutbacks += step.cutbacks;
    s.augmentations += step.augmentations;
    s.snap_throughs += step.snap_throughs;
    if (unstable) ++s.unstable_steps;
    if (critical) ++s.critical_steps;
    s.bifurcations += bifurcations;
    if (phase == Phase::kMotion && !outcomes.empty()) {
      ++s.motion_steps;
      s.motion_newton_iterations += step.iterations;
      s.motion_augmentations += step.augmentations;
      s.motion_snap_throughs += step.snap_throughs;
    }
    result_.steps.push_back(std::move(step));
    if (observer_) observer_(result_.steps.back(), planned_);
    return true;
  }

  const Job& job_;
  const StepObserver& observer_;
  Motion motion_;  // the robot as the steps record it; each cable moves its own World
  std::vector<std::unique_ptr<World>> worlds_;  // per cable
  std::vector<std::unique_ptr<CableRun>> cables_;
  std::vector<std::vector<double>> node_s_;  // per cable, cable_node_s()
  std::vector<std::vector<AttachmentTarget>> mounted_;
  std::vector<std::vector<AttachmentTarget>> straight_;
  std::vector<bool> contact_from_start_;  // per cable: contact on during weight and mounting
  // The mounting's steps, decided once the attachments' straight and mounted poses are known
  // (weigh()): the travel from the straight cable and the contact ramp, 0 when idle.
  int travel_steps_ = 0;
  int ramp_steps_ = 0;
  RunResult result_;
  int planned_ = 0;
};

}  // namespace

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::kInit:
      return "init";
    case Phase::kWeight:
      return "weight";
    case Phase::kMotion:
      return "motion";
  }
  return "?";
}

RunResult run_job(const Job& job, const StepObserver& observer) {
  Runner runner(job, observer);
  return runner.run();
}

}  // namespace wiresim
