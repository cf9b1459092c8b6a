// `mmrl export`: a run's checkpoint -> ONNX (raw observation in, action mean out, metadata).
#include <cstdio>
#include <memory>

#include "native/cli/commands.h"
#include "native/onnx/onnx_export.h"
#include "native/onnx/onnx_policy.h"
#include "native/onnx/weights_checksum.h"
#include "native/tasks/run_database.h"
#include "native/ppo/run_info.h"
#include "native/tasks/task_env.h"
#include "native/ppo/trainer.h"
#include "shared/io/atomic_file.h"

namespace {

using namespace mmrl;

struct ExportArgs { std::string run, from, out, db, cache = "runs/.cache"; };

void run_export(const ExportArgs& a) {
  if (a.run.empty() == a.from.empty()) throw std::runtime_error("export: give exactly one of --run or --from");
  io::check_writable(a.out);
  if (!a.from.empty()) {
    onnx_policy::restamp_onnx(a.from, a.out);
    const auto check = onnx_policy::OnnxPolicy::load(a.out);  // with its checksum, as the page loads it
    std::printf("wrote %s from %s: the same graph, %s %s\n", a.out.c_str(), a.from.c_str(),
                onnx_policy::kWeightsChecksumKey, check.metadata_props().at(onnx_policy::kWeightsChecksumKey).c_str());
    return;
  }
  const std::string checkpoint = a.run + "/checkpoint.pt";
  const ppo::RunInfo info = ppo::read_run_info(a.run);
  const ppo::PpoConfig c = ppo::Trainer::checkpoint_config(checkpoint);
  const Database db = tasks::run_database(a.db.empty() ? info.db_file : a.db, a.cache);
  if (db.id != info.database_id)
    throw std::runtime_error("export: database id differs from the one " + a.run + " was trained on");
  const SearchIndex index(db);
  ppo::Trainer trainer(c, tasks::make_task_batch(c.env, db, index, c.num_envs, ppo::task_options(c)));
  trainer.load_checkpoint(checkpoint);
  onnx_policy::PolicyWeights w = trainer.policy_weights();
  w.meta.database_id = db.id;
  w.meta.command_line = info.command_line;
  onnx_policy::export_onnx(w, a.out);
  const auto check = onnx_policy::OnnxPolicy::load(a.out);  // re-read: what the page will load
  std::printf("wrote %s: obs %d -> action %d, %lld training steps, db %s\n", a.out.c_str(), check.observation_size(),
              check.action_size(), static_cast<long long>(w.meta.training_steps),
              onnx_policy::database_id_hex(db.id).c_str());
}

mmrl::cli::Registrar reg("export", [](CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand("export", "Export a training run's policy to ONNX (or re-stamp an ONNX file with its weights checksum)");
  cmd->add_option("--run", a->run, "run directory (holds checkpoint.pt, run.json)")->check(CLI::ExistingDirectory);
  cmd->add_option("--from", a->from,
                  "instead of a run: an ONNX policy exported before weight checksums, re-written with its checksum "
                  "(graph and weights unchanged)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "ONNX file to write")->required();
  cmd->add_option("--db", a->db, "database file (default: the run's)")->check(CLI::ExistingFile);
  cmd->add_option("--cache", a->cache, "where the default database is cached")->capture_default_str();
  cmd->callback([a] { run_export(*a); });
});

}  // namespace
