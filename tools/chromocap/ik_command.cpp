// chromocap ik learn: the §4.3 covariances R, Q, P learned on simulated training motion
// (tools/common/ik_training.h), written as a chromocap-ik-covariances file for --ik.
#include "commands.h"

#include "assets.h"
#include "ik_training.h"
#include "session.h"

#include <iostream>
#include <memory>

namespace chromocap::cli {

namespace {

struct IkLearnArgs {
  eval::SessionOptions session;
  eval::IkTrainingOptions training;
  std::string output;
};

int runIkLearn(IkLearnArgs& a) {
  Result<std::unique_ptr<eval::Session>> session = eval::openSession(a.session);
  if (!session) {
    std::cerr << "chromocap ik learn: " << session.message() << "\n";
    return 2;
  }
  Result<eval::IkTrainingReport> report =
      eval::learnIkCovariancesFromSimulation(**session, a.session.tracker, a.session.camera, a.training);
  if (!report) {
    std::cerr << "chromocap ik learn: " << report.message() << "\n";
    return 1;
  }
  if (Status s = eval::writeTextFile(a.output, formatIkCovariances(report->covariances)); !s) {
    std::cerr << "chromocap ik learn: " << s.message() << "\n";
    return 1;
  }
  const IkCovariances& c = report->covariances;
  std::cout << "learned on " << report->trainingFrames << " of " << report->frames
            << " frames: R = " << c.constraint(0, 0) << " / " << c.constraint(1, 1)
            << " px^2, prior translation sd " << std::sqrt(c.prior(0, 0)) << " / "
            << std::sqrt(c.prior(1, 1)) << " / " << std::sqrt(c.prior(2, 2)) << " mm, wrote "
            << a.output << "\n";
  return 0;
}

}  // namespace

void addIkCommand(CLI::App& app, int& exitCode) {
  CLI::App* ik = app.add_subcommand("ik", "Inverse kinematics (§4.3): learn its covariances");
  ik->require_subcommand(1);
  auto args = std::make_shared<IkLearnArgs>();
  CLI::App* learn = ik->add_subcommand(
      "learn", "Learn R, Q and P (§4.3, §5.3.4) by tracking simulated natural motion against its\n"
               "ground truth; the result is what --ik FILE reads");
  addSessionOptions(*learn, args->session);
  learn->add_option("-o,--output", args->output, "Covariances file to write")->required();
  learn->add_option("--keys", args->training.keyPoses, "Natural poses visited")->capture_default_str();
  learn->add_option("--frames-per-key", args->training.framesPerKey, "Frames per transition")->capture_default_str();
  learn->add_option("--seed", args->training.seed, "Training motion and simulation seed")->capture_default_str();
  learn->add_option("--rounds", args->training.rounds, "Learn, re-track with the result, learn again")->capture_default_str();
  learn->callback([args, &exitCode] { exitCode = runIkLearn(*args); });
}

}  // namespace chromocap::cli
