#include "harness/grade/preflight.h"

#include <cstdint>
#include <limits>

namespace shadecheck {
namespace {

// What a case costs to render and to compute the reference of, in pixel-object pairs.
std::int64_t Cost(const CaseSpec& spec) {
  return std::int64_t{spec.scene.width} * spec.scene.height *
         static_cast<std::int64_t>(spec.scene.objects.size());
}

const CaseSpec* Cheapest(const std::vector<CaseSpec>& cases, bool golden) {
  const CaseSpec* best = nullptr;
  for (const CaseSpec& spec : cases) {
    if (spec.expect_xfail || spec.golden != golden || spec.scene.objects.empty()) continue;
    if (best == nullptr || Cost(spec) < Cost(*best)) best = &spec;
  }
  return best;
}

}  // namespace

const CaseSpec* PreflightCase(const std::vector<CaseSpec>& selection,
                              const std::vector<CaseSpec>& all) {
  // A case with a formula checks this machine's GL against the reference; a golden case only
  // against an image recorded on some machine, so it serves when the suite has no other.
  for (const bool golden : {false, true}) {
    if (const CaseSpec* chosen = Cheapest(selection, golden)) return chosen;
    if (const CaseSpec* chosen = Cheapest(all, golden)) return chosen;
  }
  return nullptr;
}

Result<Environment> RunPreflight(const CaseSpec& spec, const std::string& lecture,
                                 const GradeConfig& config, const std::function<bool()>& stop) {
  Suite suite;
  suite.cases = {spec};
  SubmissionPlan plan = PlanSubmission(suite, lecture);
  if (!plan.problem.empty()) {
    return Fail("error: the grader cannot check this machine: " + plan.problem);
  }
  std::optional<CaseResult> result;
  Environment environment;
  GradeCallbacks callbacks;
  callbacks.on_case = [&result](const SubmissionPlan&, const CaseResult& r) { result = r; };
  callbacks.on_environment = [&environment](const Environment& e) { environment = e; };
  callbacks.stop = stop;
  const GradeRun run = Grade({std::move(plan)}, config, callbacks);
  if (run.interrupted) return Fail(std::string(kPreflightStopped));
  if (!result) return Fail("error: the grader's check of this machine reported nothing");
  if (result->status != CaseStatus::kPass) {
    std::string what(StatusName(result->status));
    if (const std::string message = ReportedMessage(*result); !message.empty()) {
      what += ": " + message;
    }
    return Fail("error: this machine cannot grade: the lecture's own shaders (" + lecture +
                ") do not pass " + spec.id + " in a worker (" + what +
                "); nobody was graded or charged");
  }
  return environment;
}

std::string RendererWarning(const Environment& environment) {
  if (environment.renderer.starts_with(kExpectedRenderer)) return "";
  return "warning: the renderer is '" + environment.renderer + "', not " +
         std::string(kExpectedRenderer) +
         ", for which the bands were derived: the lecture's shaders pass the check here, but "
         "other cases may differ";
}

}  // namespace shadecheck
