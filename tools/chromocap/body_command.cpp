// chromocap body db build | simulate | evaluate
#include "body_commands.h"

#include "assets.h"
#include "body_evaluation.h"
#include "colour_calibration.h"
#include "bvh_body.h"
#include "sim/body_sequences.h"
#include "sim/body_simulator.h"

#include "chromocap/platform/atomic_file.h"
#include "chromocap/platform/mapped_file.h"
#include "chromocap/platform/png_file.h"

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace chromocap::cli {
namespace {

std::string defaultShirtPath() { return eval::dataDirectory() + "/garments/shirt20.garment"; }

Result<Garment> loadShirt(const std::string& path) {
  Result<Garment> g = eval::loadGarment(path.empty() ? defaultShirtPath() : path);
  if (!g) return g;
  if (g->kind != GarmentKind::kBody)
    return Status::error((path.empty() ? defaultShirtPath() : path) + ": garment '" + g->name +
                         "' is a hand garment; the body needs a 'kind body' garment (deploy/garments/shirt20.garment)");
  return g;
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

struct SimulateArgs {
  std::string garment, output, sequence = "medley";
  int frames = 0;
  bool lamp = false;
  double delayMs = 0;
  std::uint64_t seed = 1;
};

int runSimulate(const SimulateArgs& a) {
  Result<Garment> garment = loadShirt(a.garment);
  Result<BodyModel> model = BodyModel::create();
  if (!garment || !model) {
    std::cerr << "chromocap body simulate: " << (garment ? model.message() : garment.message()) << "\n";
    return 2;
  }
  Result<sim::BodySequence> seq = sim::BodySequence::make(a.sequence, a.frames, a.seed);
  if (!seq) {
    std::cerr << "chromocap body simulate: " << seq.message() << "\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(a.output, ec);
  sim::BodySimulationConfig config;
  config.lamp = a.lamp;
  config.view1DelaySeconds = a.delayMs / 1000.0;
  config.seed = a.seed;
  sim::BodySimulator simulator(*model, *garment, config);
  std::string truth;
  for (int i = 0; i < seq->frameCount(); ++i) {
    const sim::BodyFrame f = simulator.render(*seq, i);
    char name[64];
    for (int v = 0; v < kBodyViews; ++v) {
      std::snprintf(name, sizeof name, "/view%d_%04d.png", v, i);
      if (Status s = platform::writePng(a.output + name, f.images[static_cast<std::size_t>(v)].view()); !s) {
        std::cerr << "chromocap body simulate: " << s.message() << "\n";
        return 1;
      }
    }
    BodyTrackResult asResult;
    asResult.found = true;
    asResult.joints3 = f.joints3;
    for (int v = 0; v < kBodyViews; ++v) asResult.views[static_cast<std::size_t>(v)].joints2 = f.views[static_cast<std::size_t>(v)].joints2;
    truth += bodyeval::jointsJsonLine(i, f.timeSeconds, asResult) + "\n";
  }
  if (Status s = eval::writeTextFile(a.output + "/truth.jsonl", truth); !s) {
    std::cerr << "chromocap body simulate: " << s.message() << "\n";
    return 1;
  }
  std::printf("wrote %d frame pairs of '%s' and truth.jsonl to %s\n", seq->frameCount(), a.sequence.c_str(), a.output.c_str());
  return 0;
}

struct EvaluateArgs {
  std::string garment, database, sequences = "reach,jumping-jacks";
  int frames = 0;
  bool noLamp = false, ablation = false, quiet = false, noDelayModel = false;
  double delayMs = 0;
  std::uint64_t seed = 1;
  std::string jsonl, bvh, picture;
  int pictureFrame = -1;
  std::string pictureSequence = "reach";
};

int runEvaluate(const EvaluateArgs& a) {
  const char* who = "chromocap body evaluate: ";
  Result<Garment> garment = loadShirt(a.garment);
  Result<BodyModel> model = BodyModel::create();
  if (!garment || !model) {
    std::cerr << who << (garment ? model.message() : garment.message()) << "\n";
    return 2;
  }
  Result<platform::DatabaseFile> db = platform::openDatabase(a.database, Verify::Full);
  if (!db) {
    std::cerr << who << db.message() << "\n";
    return 2;
  }
  if (Status s = dbbuild::checkBodyDatabase(db->view(), *garment); !s) {
    std::cerr << who << s.message() << "\n";
    return 2;
  }
  Result<ColourModel> colours = eval::fitColourModelFromSimulation(*model, *garment);
  if (!colours) {
    std::cerr << who << colours.message() << "\n";
    return 1;
  }
  std::vector<bodyeval::NamedConfig> configs = bodyeval::priorComparison();
  if (a.ablation) {
    BodyTrackerConfig noPrior, noWb;
    noPrior.posePrior = false;
    noWb.whiteBalance = false;
    configs.insert(configs.begin() + 1, {{"no prior", noPrior}, {"no wb", noWb}});
  }
  bodyeval::EvaluationOptions options;
  options.sequences = splitList(a.sequences);
  options.frames = a.frames;
  options.lamp = !a.noLamp;
  options.view1DelaySeconds = a.delayMs / 1000.0;
  options.modelDelay = !a.noDelayModel;
  options.seed = a.seed;
  std::string jsonl;
  std::vector<BodyPose> bvhPoses;
  bool pictureWritten = false;
  int pictureFrame = -1;
  const bodyeval::FrameCallback onFrame = [&](const std::string& seq, const std::string& config,
                                              const sim::BodyFrame& frame, const bodyeval::FrameRecord& rec) {
    if (std::getenv("CHROMOCAP_BODY_TRACE"))
      std::fprintf(stderr, "%s %s %d err %.1f prior %.1f ik %.2f px c %d/%d\n", seq.c_str(), config.c_str(), rec.frame,
                   rec.errorMm, rec.priorErrorMm, rec.result.ikRmsPx, rec.result.views[0].constraints,
                   rec.result.views[1].constraints);
    if (config != configs.front().name) return;  // outputs are of our method
    if (!a.jsonl.empty()) jsonl += bodyeval::jointsJsonLine(rec.frame, rec.seconds, rec.result) + "\n";
    if (!a.bvh.empty() && seq == options.sequences.front()) bvhPoses.push_back(rec.result.found ? rec.result.pose : BodyModel::neutralPose());
    if (!a.picture.empty() && seq == a.pictureSequence && !pictureWritten) {
      const bool wanted = a.pictureFrame >= 0 ? rec.frame == a.pictureFrame : false;
      if (wanted) {
        pictureWritten = platform::writePng(a.picture, bodyeval::sideBySide(frame, rec.result).view()).isOk();
        pictureFrame = rec.frame;
      }
    }
  };
  Result<std::vector<bodyeval::SequenceScore>> scores =
      bodyeval::evaluate(*model, *garment, *colours, db->view(), configs, options, onFrame);
  if (!scores) {
    std::cerr << who << scores.message() << "\n";
    return 1;
  }
  std::printf("%-16s %-18s %7s %7s %12s %12s %10s %8s\n", "sequence", "configuration", "frames", "found",
              "RMS joint mm", "lookup mm", "median ms", "p90 ms");
  for (const auto& s : *scores)
    for (const auto& c : s.configs)
      std::printf("%-16s %-18s %7d %7d %12.1f %12.1f %10.2f %8.2f\n", s.sequence.c_str(), c.config.c_str(), c.frames,
                  c.found, c.rmsJointMm, c.rmsPriorMm, c.medianMs, c.p90Ms);
  for (std::size_t c = 0; c < configs.size(); ++c)
    std::printf("%-16s %-18s %7s %7s %12.1f\n", "all", configs[c].name.c_str(), "", "", bodyeval::overallRms(*scores, c));
  if (!a.jsonl.empty())
    if (Status s = eval::writeTextFile(a.jsonl, jsonl); !s) return std::cerr << who << s.message() << "\n", 1;
  if (!a.bvh.empty())
    if (Status s = eval::writeTextFile(a.bvh, exporting::formatBodyBvh(*model, bvhPoses, 1.0 / 30.0)); !s)
      return std::cerr << who << s.message() << "\n", 1;
  if (!a.picture.empty()) {
    if (!pictureWritten) return std::cerr << who << "no frame " << a.pictureFrame << " in '" << a.pictureSequence << "' for --picture\n", 2;
    std::printf("picture: %s (%s frame %d)\n", a.picture.c_str(), a.pictureSequence.c_str(), pictureFrame);
  }
  return 0;
}

}  // namespace

int runBodyEvaluation(const std::string& database, const std::string& garment) {
  EvaluateArgs a;
  a.database = database;
  a.garment = garment;
  return runEvaluate(a);
}

int runBodyDatabaseBuild(const BodyDatabaseArgs& a) {
  const char* who = "chromocap body db build: ";
  Result<Garment> garment = loadShirt(a.garment);
  if (!garment) return std::cerr << who << garment.message() << "\n", 2;
  Result<BodyModel> model = BodyModel::create(a.shape);
  if (!model) return std::cerr << who << model.message() << "\n", 2;
  const auto start = std::chrono::steady_clock::now();
  std::string last;
  dbbuild::Progress progress = [&](const char* stage, std::size_t done, std::size_t total) {
    if (a.quiet || (last == stage && done != total)) return;
    last = stage;
    std::fprintf(stderr, "%s %zu / %zu\n", stage, done, total);
  };
  Result<DatabaseWriter> writer = dbbuild::buildBodyDatabase(*model, *garment, a.options, progress);
  if (!writer) return std::cerr << who << writer.message() << "\n", 1;
  if (Status s = platform::writeDatabaseFile(a.output, *writer); !s) return std::cerr << who << s.message() << "\n", 1;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("wrote %s: %zu body entries, %zu bytes, %.1f s\n", a.output.c_str(), writer->size(),
              writer->serialisedSize(), seconds);
  return 0;
}

void addBodyCommand(CLI::App& app, int& exitCode) {
  CLI::App* body = app.add_subcommand("body", "The upper body in the colour shirt, two cameras (thesis ch. 6)");
  body->require_subcommand(1);

  CLI::App* db = body->add_subcommand("db", "The body's pose database");
  db->require_subcommand(1);
  auto dbArgs = std::make_shared<BodyDatabaseArgs>();
  CLI::App* build = db->add_subcommand("build", "Sample natural upper-body poses (§4.1.1), render the shirt, write a database");
  build->add_option("-o,--output", dbArgs->output, "Database file to write (atomically)")->required();
  build->add_option("-n,--entries", dbArgs->options.entries, "Number of entries")->capture_default_str();
  build->add_option("--garment", dbArgs->garment, "Shirt garment file (default: deploy/garments/shirt20.garment)");
  build->add_option("--arm-mm", dbArgs->shape.armLengthMm, "Arm length, shoulder to wrist, mm (§6.1.2)")->capture_default_str();
  build->add_option("--shoulders-mm", dbArgs->shape.shoulderWidthMm, "Shoulder width, mm (§6.1.2)")->capture_default_str();
  build->add_option("--seed", dbArgs->options.seed, "Random seed")->capture_default_str();
  build->add_option("--threads", dbArgs->options.threads, "Worker threads (0: all cores)")->capture_default_str();
  build->add_option("--code-bits", dbArgs->options.codeBits, "§4.2 code length in bits")->capture_default_str();
  build->add_flag("-q,--quiet", dbArgs->quiet, "No progress output");
  build->callback([dbArgs, &exitCode] { exitCode = runBodyDatabaseBuild(*dbArgs); });

  auto simArgs = std::make_shared<SimulateArgs>();
  CLI::App* simulate = body->add_subcommand("simulate", "Render a two-camera shirt sequence: view0_NNNN.png, view1_NNNN.png, truth.jsonl");
  simulate->add_option("-o,--output", simArgs->output, "Output directory")->required();
  simulate->add_option("--sequence", simArgs->sequence, "reach, jumping-jacks or medley")->capture_default_str();
  simulate->add_option("--garment", simArgs->garment, "Shirt garment file");
  simulate->add_option("--frames", simArgs->frames, "Frames (0: the sequence's length)");
  simulate->add_flag("--lamp", simArgs->lamp, "A tungsten lamp that swells and fades (§6.3's mixed light)");
  simulate->add_option("--delay-ms", simArgs->delayMs, "View 1 this much later than view 0 (unsynchronised webcams, 0..50)");
  simulate->add_option("--seed", simArgs->seed, "Seed")->capture_default_str();
  simulate->callback([simArgs, &exitCode] { exitCode = runSimulate(*simArgs); });

  auto evalArgs = std::make_shared<EvaluateArgs>();
  CLI::App* evaluate = body->add_subcommand("evaluate", "§6.3: RMS joint error with and without the pose prior and white balance");
  evaluate->add_option("--db", evalArgs->database, "Body database (chromocap body db build)")->required();
  evaluate->add_option("--garment", evalArgs->garment, "Shirt garment file (default: deploy/garments/shirt20.garment)");
  evaluate->add_option("--sequences", evalArgs->sequences, "Comma-separated: reach, jumping-jacks, medley")->capture_default_str();
  evaluate->add_option("--frames", evalArgs->frames, "Frames per sequence (0: its length)");
  evaluate->add_flag("--no-lamp", evalArgs->noLamp, "Plain light (no tungsten lamp)");
  evaluate->add_flag("--ablation", evalArgs->ablation, "Also prior only and white balance only");
  evaluate->add_option("--delay-ms", evalArgs->delayMs, "View 1 this much later than view 0 (0..50)");
  evaluate->add_flag("--no-delay-model", evalArgs->noDelayModel,
                     "Do not tell the tracker the --delay-ms offset (the views fused as if simultaneous)");
  evaluate->add_option("--seed", evalArgs->seed, "Seed")->capture_default_str();
  evaluate->add_option("--jsonl", evalArgs->jsonl, "Write our method's joints, one JSON line per frame");
  evaluate->add_option("--bvh", evalArgs->bvh, "Write our method's motion on the first sequence as BVH");
  evaluate->add_option("--picture", evalArgs->picture, "PNG: both views side by side with true (white) and tracked (green) skeletons");
  evaluate->add_option("--picture-frame", evalArgs->pictureFrame, "Frame for --picture");
  evaluate->add_option("--picture-sequence", evalArgs->pictureSequence, "Sequence for --picture")->capture_default_str();
  evaluate->callback([evalArgs, &exitCode] { exitCode = runEvaluate(*evalArgs); });
}

}  // namespace chromocap::cli
