// chromocap db build | db info
#include "commands.h"

#include "assets.h"
#include "body_commands.h"
#include "database_builder.h"

#include "chromocap/platform/atomic_file.h"
#include "chromocap/platform/mapped_file.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>

namespace chromocap::cli {

namespace {

struct BuildArgs {
  std::string output;
  std::string garment;
  float handLength = 190.0f;
  HandSide hand = HandSide::kLeft;
  dbbuild::BuildOptions options;
  bool quiet = false;
};

int runBuild(const BuildArgs& a) {
  Result<Garment> garment = eval::loadGarment(a.garment.empty() ? eval::defaultGarmentPath() : a.garment);
  if (!garment) {
    std::cerr << "chromocap db build: " << garment.message() << "\n";
    return 2;
  }
  if (garment->kind == GarmentKind::kBody) {  // the shirt of ch. 6: the body's sampling
    BodyDatabaseArgs body;
    body.output = a.output;
    body.garment = a.garment;
    body.options.entries = a.options.entries;
    body.options.seed = a.options.seed;
    body.options.threads = a.options.threads;
    body.options.codeBits = a.options.codeBits;
    body.quiet = a.quiet;
    return runBodyDatabaseBuild(body);
  }
  const HandModel model = HandModel::create(a.handLength, a.hand);
  const auto start = std::chrono::steady_clock::now();
  std::string lastStage;
  int lastPercent = -1;
  // One bar per stage, redrawn in place every 2%, with the time since the build started:
  //   rendering entries        [##########..........]  50%   10000 / 20000    31 s
  dbbuild::Progress progress = [&](const char* stage, std::size_t done, std::size_t total) {
    if (a.quiet) return;
    const int percent = total ? static_cast<int>(100 * done / total) : 100;
    if (stage == lastStage && percent / 2 == lastPercent / 2) return;
    if (stage != lastStage && !lastStage.empty()) std::fputc('\n', stderr);
    lastStage = stage;
    lastPercent = percent;
    constexpr int kBar = 20;
    char bar[kBar + 1];
    for (int i = 0; i < kBar; ++i) bar[i] = i < percent * kBar / 100 ? '#' : '.';
    bar[kBar] = '\0';
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "\r%-24s [%s] %3d%% %8zu / %-8zu %5.0f s", stage, bar, percent, done, total, elapsed);
  };
  Result<DatabaseWriter> writer = dbbuild::buildDatabase(model, *garment, a.options, progress);
  if (!a.quiet) std::fputc('\n', stderr);
  if (!writer) {
    std::cerr << "chromocap db build: " << writer.message() << "\n";
    return 1;
  }
  if (Status s = platform::writeDatabaseFile(a.output, *writer); !s) {
    std::cerr << "chromocap db build: " << s.message() << "\n";
    return 1;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("wrote %s: %zu entries, %zu bytes, %.1f s\n", a.output.c_str(), writer->size(),
              writer->serialisedSize(), seconds);
  return 0;
}

int runInfo(const std::string& path) {
  Result<platform::DatabaseFile> db = platform::openDatabase(path, Verify::Full);
  if (!db) {
    std::cerr << "chromocap db info: " << db.message() << "\n";
    return 1;
  }
  const DatabaseView& v = db->view();
  const DatabaseMetadata& m = v.metadata();
  std::printf("%s\n  entries          %zu\n  bytes            %zu\n  hand             %s, length %.1f mm\n"
              "  garment          %s (table hash %016llx)\n  render camera    %dx%d fx %.1f fy %.1f\n"
              "  reference depth  %.0f mm\n  codes            %s\n  builder          %s, seed %llu\n"
              "  description      %s\n",
              path.c_str(), v.size(), db->file().bytes().size(), toString(m.handSide), static_cast<double>(m.handLengthMm),
              m.garmentName.c_str(), static_cast<unsigned long long>(m.garmentTableHash),
              m.renderCamera.width, m.renderCamera.height, m.renderCamera.fx, m.renderCamera.fy,
              static_cast<double>(m.referenceDepthMm),
              v.hasCodes() ? (std::to_string(v.codeBits()) + " bits").c_str() : "none",
              m.builderVersion.c_str(), static_cast<unsigned long long>(m.builderSeed),
              m.description.c_str());
  return 0;
}

}  // namespace

void addDatabaseCommands(CLI::App& app, int& exitCode) {
  CLI::App* db = app.add_subcommand("db", "Build or inspect a pose database (thesis §4.1)");
  db->require_subcommand(1);

  auto args = std::make_shared<BuildArgs>();
  CLI::App* build = db->add_subcommand("build", "Sample natural poses, render them and write a database file");
  build->add_option("-o,--output", args->output, "Database file to write (atomically)")->required();
  build->add_option("-n,--entries", args->options.entries, "Number of entries")->capture_default_str();
  build->add_option("--orientations", args->options.orientationsPerArticulation,
                    "Orientations rendered per sampled articulation")->capture_default_str();
  build->add_option("--seed", args->options.seed, "Random seed (same seed, same file)")->capture_default_str();
  build->add_option("--hand-length", args->handLength, "Hand length in mm (§6.1.1: 170..290)")->capture_default_str();
  build->add_option("--hand", args->hand, "left (the thesis' glove) or right (the mirrored model, two-hand tracking)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, HandSide>{{"left", HandSide::kLeft}, {"right", HandSide::kRight}}))
      ->capture_default_str();
  build->add_option("--garment", args->garment, "Garment file (default: deploy/garments/glove20.garment); a 'kind body' garment (shirt20) builds a body database");
  build->add_option("--max-tilt", args->options.orientations.maxTiltDeg, "Largest out-of-plane tilt, degrees")->capture_default_str();
  build->add_option("--max-roll", args->options.orientations.maxRollDeg, "Largest in-plane roll, degrees")->capture_default_str();
  build->add_option("--threads", args->options.threads, "Worker threads (0: all cores)")->capture_default_str();
  build->add_option("--code-bits", args->options.codeBits,
                    "Learned §4.2 code length in bits (0: no codes, brute-force lookup only)")->capture_default_str();
  build->add_option("--description", args->options.description, "Free text stored in the file");
  build->add_flag("-q,--quiet", args->quiet, "No progress output");
  build->callback([args, &exitCode] { exitCode = runBuild(*args); });

  auto infoPath = std::make_shared<std::string>();
  CLI::App* info = db->add_subcommand("info", "Validate a database file and print its header");
  info->add_option("database", *infoPath, "Database file")->required();
  info->callback([infoPath, &exitCode] { exitCode = runInfo(*infoPath); });
}

}  // namespace chromocap::cli
