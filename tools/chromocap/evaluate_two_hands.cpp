#include "evaluate_two_hands.h"

#include "assets.h"
#include "two_hand_run.h"

#include "chromocap/platform/png_file.h"

#include <iostream>

namespace chromocap::cli {

int runTwoHandEvaluate(const eval::SessionOptions& first, const TwoHandEvaluateArgs& args,
                       std::vector<std::string> sequences, const SimOptions& sim, bool perFrame,
                       const std::string& markdown) {
  eval::TwoHandSessionOptions options;
  options.first = first;
  options.secondDatabase = args.secondDatabase;
  options.secondGarment = args.secondGarment;
  options.multi.challengeInterval = args.challenge;
  Result<std::unique_ptr<eval::TwoHandSession>> opened = eval::openTwoHandSession(options);
  if (!opened) {
    std::cerr << "chromocap evaluate: " << opened.message() << "\n";
    return 2;
  }
  eval::TwoHandSession& s = **opened;
  if (sequences.empty()) sequences = poses::TwoHandSequence::names();
  sim::SimulationConfig config = sim.config();
  config.camera = s.tracker->tracker(0).camera();
  sim::TwoHandSimulator simulator({sim::SimulatedHand{&s.model(0), s.garment(0)}, sim::SimulatedHand{&s.model(1), s.garment(1)}},
                                  config);
  std::vector<eval::TwoHandMetrics> all;
  for (const std::string& name : sequences) {
    Result<poses::TwoHandSequence> seq = poses::TwoHandSequence::make(name, sim.frames, sim.seed);
    if (!seq) {
      std::cerr << "chromocap evaluate: --sequence: " << seq.message() << "\n";
      return 2;
    }
    eval::TwoHandRunOptions runOptions;
    runOptions.perFrame = perFrame ? &std::cout : nullptr;
    runOptions.pictureTiles = args.picture.empty() ? 0 : 6;
    if (!args.picture.empty() && !args.pictureFrames.empty()) runOptions.pictureFrames = args.pictureFrames;
    eval::TwoHandRun run = eval::runTwoHands(*s.tracker, simulator, *seq, {&s.model(0), &s.model(1)}, runOptions);
    all.push_back(run.metrics);
    if (!args.picture.empty()) {
      const std::string path = args.picture + "-" + name + ".png";
      if (Status st = platform::writePng(path, run.picture.view()); !st) {
        std::cerr << "chromocap evaluate: " << st.message() << "\n";
        return 1;
      }
      std::cerr << "wrote " << path << "\n";
    }
  }
  const std::string text = eval::twoHandTable(all);
  std::cout << "databases " << first.database << " (" << s.first->database.view().size() << " entries, "
            << toString(s.model(0).side()) << ") and " << args.secondDatabase << " ("
            << s.secondDatabase.view().size() << " entries, " << toString(s.model(1).side()) << "), seed "
            << sim.seed << ", background " << sim.background << "\n" << text;
  if (!markdown.empty())
    if (Status st = eval::writeTextFile(markdown, text); !st) {
      std::cerr << "chromocap evaluate: " << st.message() << "\n";
      return 1;
    }
  return 0;
}

}  // namespace chromocap::cli
