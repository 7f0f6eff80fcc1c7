#include "pictures/replay/replay_page.h"

#include "pictures/replay/replay_density.h"
#include "pictures/svg_writer.h"
#include "refinery/trajectory_timing.h"

// The page's parts, embedded at build time (apps/lib/CMakeLists.txt, in namespace refinery
// as refinery_embed_text writes them): three.js and its OrbitControls from Debian's
// libjs-three, the viewer from pictures/replay/viewer/.
namespace refinery {
extern const char* const kThreeJs;
extern const char* const kOrbitControlsJs;
extern const char* const kReplayCss;
extern const char* const kReplayBodyHtml;
extern const char* const kReplayGeometryJs;
extern const char* const kReplayPlayerJs;
extern const char* const kReplayOverlaysJs;
extern const char* const kReplayControlsJs;
extern const char* const kReplayMainJs;
}  // namespace refinery

namespace refinery::app {

namespace {

/// JSON inside <script> must not close the element: "</" becomes "<\/" (the same string
/// to a JSON parser).
std::string scriptSafe(std::string text) {
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
    text.replace(at, 2, "<\\/");
  return text;
}

void script(std::string& page, const char* name, const char* code) {
  page += "<script data-part=\"";
  page += name;
  page += "\">\n";
  page += code;
  page += "\n</script>\n";
}

}  // namespace

std::string renderReplayPage(const nlohmann::json& replay) {
  const std::string title = replay.value("title", std::string("Refinery replay"));
  std::string page;
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  // Nothing may be fetched: no network, no other file (docs/viewer.md).
  page +=
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
      "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:\">\n";
  page += "<title>" + detail::xmlEscape(title) + "</title>\n<style>\n";
  page += kReplayCss;
  page += "</style>\n</head>\n<body data-ready=\"0\">\n";
  page += kReplayBodyHtml;
  page += "<script type=\"application/json\" id=\"replay-data\">";
  page += scriptSafe(replay.dump());
  page += "</script>\n";
  script(page, "three.js r111 (Debian libjs-three)", kThreeJs);
  script(page, "OrbitControls (Debian libjs-three)", kOrbitControlsJs);
  script(page, "viewer: geometry", kReplayGeometryJs);
  script(page, "viewer: player", kReplayPlayerJs);
  script(page, "viewer: overlays", kReplayOverlaysJs);
  script(page, "viewer: controls", kReplayControlsJs);
  script(page, "viewer: main", kReplayMainJs);
  page += "</body>\n</html>\n";
  return page;
}

std::string renderRunReplay(Pipeline& pipeline, const DomainProblem& problem,
                            const RunOutcome& outcome, std::uint64_t seed,
                            const SampleRecorder* recorder, const std::string& subtitle) {
  ReplayInput input;
  input.outcome = &outcome;
  input.robot = pipeline.robot().get();
  input.urdf = pipeline.config().robot;
  input.limits = robotTimingLimits(*pipeline.robot(), pipeline.config().timing);
  input.hints = pictureHintsOf(problem.pddlProblem(), *problem.scene());
  input.title = std::string(toString(outcome.status)) + " \xc2\xb7 " +
                std::to_string(outcome.plan.size()) + "-step plan \xc2\xb7 " +
                std::to_string(outcome.final_refinement.mp_calls) + " motion-planner calls";
  input.subtitle = subtitle;
  input.recorder = recorder;
  input.densities = detail::replay::learnedDensities(pipeline, problem, seed, Deadline::in(30.0));
  return renderReplayPage(replayJson(input));
}

}  // namespace refinery::app
