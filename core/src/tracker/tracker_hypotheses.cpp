// Tracker::chooseHypothesis(): §4.3 / §5.3.4 from more than one prior (hypothesis_stage.h has
// the hypotheses, the score and the measurements behind the order).
#include "chromocap/tracker.h"

#include "tracker/pipeline.h"

namespace chromocap {

void Tracker::chooseHypothesis(const Frame& frame, const HandPose& prior, const HandPose& searched, Fit& answer,
                               bool& answerRendered, int& rendered, std::uint64_t& t) {
  tracking::HypothesisStage& hypotheses = *p_->hypotheses;
  StageTimes& times = diagnostics_.times;
  const ImageRegion& region = diagnostics_.refined;
  auto scoreTime = [&] {  // the scores' renders count as the IK's
    const std::uint64_t t1 = now();
    times.ik += t1 - t;
    t = t1;
  };
  // (a)'s answer scored on its rendering, which §5.3.5 and the gate read after it.
  int glove = 0, kept = 0;
  if (answer.refined) {
    rendered = p_->render->render(answer.pose, region, tracking::RenderMaps::kPatchIds);
    answerRendered = true;
    kept = hypotheses.agreement(p_->render->patchIds(), p_->classify.ids(), region, glove);
  }
  const int alternatives =
      answer.refined && hypotheses.worthTrying(kept, glove)
          ? hypotheses.prepare(database_,
                               std::span<const Neighbour>(diagnostics_.neighbours.data(),
                                                          config_.stages.blend ? static_cast<std::size_t>(diagnostics_.neighbourCount) : 1),
                               p_->blend.weights(), diagnostics_.crop, database_.metadata().referenceDepthMm,
                               model_.handLengthMm() / database_.metadata().handLengthMm, p_->ik->previous(),
                               prior, searched)
          : 0;
  scoreTime();
  // Each other hypothesis: `rounds` IK rounds, scored on the rendering the next round would
  // draw; the best so far gets the remaining rounds from it. `live`: the refine stage's maps
  // are the best fit's (before another fit overwrites them they are copied).
  const int rounds = hypotheses.roundsBeforeScore(config_.ikRounds);
  int bestScore = kept;
  bool live = true;
  for (int i = 0; i < alternatives; ++i) {
    if (live) hypotheses.keepRefined(p_->refine->patches(), p_->refine->regionColours(), region);
    live = false;
    const HandPose& h = hypotheses.hypothesis(i);
    Fit fit = fitPrior(frame, h, rounds, t);
    if (!fit.refined) continue;  // h renders nothing in the region
    const bool more = fit.open && fit.rounds < config_.ikRounds;
    const int area = p_->render->render(fit.pose, region, more ? tracking::RenderMaps::kAll : tracking::RenderMaps::kPatchIds);
    answerRendered = false;
    int g = 0;
    const int score = hypotheses.agreement(p_->render->patchIds(), p_->classify.ids(), region, g);
    if (hypotheses.replaces(score, kept, glove) && score > bestScore) {
      const int scored = fit.rounds;
      continueFit(fit, h, config_.ikRounds, more);
      bestScore = score;
      answer = fit;
      live = true;
      answerRendered = fit.rounds == scored;  // no round moved it since its score's rendering
      rendered = area;
      diagnostics_.hypothesis = static_cast<int>(hypotheses.source(i));
    }
    scoreTime();
  }
  if (alternatives > 0) diagnostics_.hypothesesFitted = alternatives + 1;
  p_->answerKept = !live;
  hypotheses.remember(diagnostics_.crop);
}

}  // namespace chromocap
