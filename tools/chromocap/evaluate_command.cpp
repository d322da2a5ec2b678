// chromocap evaluate: the §6.2 measures on simulated sequences with ground truth.
#include "commands.h"
#include "sim_options.h"

#include "assets.h"
#include "sequence_run.h"
#include "session.h"

#include "chromocap/platform/png_file.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

namespace chromocap::cli {

namespace {

struct EvaluateArgs {
  eval::SessionOptions session;
  std::vector<std::string> sequences;
  SimOptions sim;
  bool perFrame = false;
  std::string strip;     // PNG path prefix: <prefix>-<sequence>.png
  std::string markdown;  // table file
};

double ms(std::uint64_t ns) { return static_cast<double>(ns) * 1e-6; }

std::string table(const std::vector<eval::SequenceMetrics>& all) {
  std::ostringstream out;
  out << "| sequence | frames | tracked | joint error mm (mean / median) | mean-pose baseline mm | "
         "2-D error px | jitter mm (truth) | classify | crop | tiny | lookup | blend | total ms |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  for (const auto& m : all) {
    std::snprintf(line, sizeof line,
                  "| %s | %d | %d | %.1f / %.1f | %.1f | %.1f | %.2f (%.2f) | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n",
                  m.name.c_str(), m.frames, m.found, m.jointErrorMm, m.jointErrorMedianMm,
                  m.meanPoseErrorMm, m.keypointErrorPx, m.jitterMm, m.truthJitterMm,
                  ms(m.medianTimes.classify), ms(m.medianTimes.crop), ms(m.medianTimes.normalise),
                  ms(m.medianTimes.lookup), ms(m.medianTimes.blend), ms(m.medianTimes.total));
    out << line;
  }
  return out.str();
}

int runEvaluate(EvaluateArgs& a) {
  Result<std::unique_ptr<eval::Session>> session = eval::openSession(a.session);
  if (!session) {
    std::cerr << "chromocap evaluate: " << session.message() << "\n";
    return 2;
  }
  eval::Session& s = **session;
  if (!a.sim.poses.empty()) a.sequences = {a.sim.poses};
  if (a.sequences.empty()) a.sequences = poses::Sequence::names();
  eval::SequenceRunner runner(s.model, s.garment, a.session.camera);
  std::vector<eval::SequenceMetrics> all;
  for (const std::string& name : a.sequences) {
    Result<poses::Sequence> seq = a.sim.sequence(name);
    if (!seq) {
      std::cerr << "chromocap evaluate: " << seq.message() << "\n";
      return 2;
    }
    eval::SimulatedFrameSource source(s.model, s.garment, a.sim.config(), std::move(seq.value()));
    eval::RunOptions options;
    options.perFrame = a.perFrame ? &std::cout : nullptr;
    options.stripTiles = a.strip.empty() ? 0 : 6;
    eval::SequenceRun run = runner.run(*s.tracker, source, options);
    all.push_back(run.metrics);
    if (!a.strip.empty()) {
      const std::string path = a.strip + "-" + name + ".png";
      if (Status st = platform::writePng(path, run.strip.view()); !st) {
        std::cerr << "chromocap evaluate: " << st.message() << "\n";
        return 1;
      }
      std::cerr << "wrote " << path << "\n";
    }
  }
  const std::string text = table(all);
  std::cout << "database " << a.session.database << " (" << s.database.view().size()
            << " entries), k = " << a.session.tracker.neighbours << ", seed " << a.sim.seed
            << ", background " << a.sim.background << "\n" << text;
  if (!a.markdown.empty())
    if (Status st = eval::writeTextFile(a.markdown, text); !st) {
      std::cerr << "chromocap evaluate: " << st.message() << "\n";
      return 1;
    }
  return 0;
}

}  // namespace

void addEvaluateCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Track simulated sequences with ground truth and report joint error, 2-D error,\n"
                  "jitter (§6.2) and time per stage");
  addSessionOptions(*cmd, args->session);
  cmd->add_option("--sequence", args->sequences, "Sequences (default: all of rigid, open-close, jiggle, alphabet, medley)");
  cmd->add_flag("--per-frame", args->perFrame, "Print one line per frame");
  cmd->add_option("--strip", args->strip, "Write <prefix>-<sequence>.png: frames with truth and estimate");
  cmd->add_option("--markdown", args->markdown, "Write the results table (Markdown) to this file");
  args->sim.addTo(*cmd);
  cmd->callback([args, &exitCode] { exitCode = runEvaluate(*args); });
}

}  // namespace chromocap::cli
