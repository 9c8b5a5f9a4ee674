/// @file
/// `grasp`: the command-line front end of the grasp-evaluation library (subcommands like git).

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "apps/bench_command.h"
#include "apps/cli_errors.h"
#include "apps/command_runner.h"
#include "apps/db_build_command.h"
#include "apps/db_command.h"
#include "apps/eval_command.h"
#include "apps/gripper_command.h"
#include "apps/scene_command.h"
#include "apps/help_formatter.h"
#include "apps/help_markdown.h"
#include "apps/plan_command.h"
#include "apps/report_command.h"
#include "apps/validate_command.h"

#ifndef GRASP_VERSION
#define GRASP_VERSION "unknown"
#endif

namespace {

/// One line for a CLI11 parse error, prefixed with the (sub)command being parsed.
std::string OneLineFailure(const CLI::App* app, const CLI::Error& e) {
  std::string name = app->get_name();
  const CLI::App* command = app;
  for (const CLI::App* sub = app; sub != nullptr;) {
    const std::vector<CLI::App*> parsed = sub->get_subcommands();
    sub = parsed.empty() ? nullptr : parsed.front();
    if (sub != nullptr) {
      name += " " + sub->get_name();
      command = sub;
    }
  }
  return name + ": error: " + grasp::apps::ParseErrorMessage(*command, e) + " (see '" + name +
         " --help')\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "Grasp planning and evaluation by disturbance-force rejection (Strandberg & Wahlberg, IEEE "
      "T-RO "
      "2006).",
      "grasp");
  app.set_version_flag("--version", std::string("grasp ") + GRASP_VERSION,
                       "Print the version and exit.");
  app.formatter(std::make_shared<grasp::apps::WrappingFormatter>());
  app.require_subcommand(1);
  app.failure_message(OneLineFailure);
  app.footer("Run 'grasp COMMAND --help' for the options of a command.");
  grasp::apps::EvalOptions eval_options;
  CLI::App* eval = grasp::apps::AddEvalCommand(app, &eval_options);
  grasp::apps::PlanCommandOptions plan_options;
  CLI::App* plan = grasp::apps::AddPlanCommand(app, &plan_options);
  CLI::App* db = app.add_subcommand(
      "db", "Grasp databases: build one over many objects, merge shards, query, export, stats.");
  db->require_subcommand(1);
  grasp::apps::DbBuildOptions db_build_options;
  CLI::App* db_build = grasp::apps::AddDbBuildCommand(db, &db_build_options);
  grasp::apps::DbOptions db_options;
  grasp::apps::AddDbCommands(db, &db_options);
  grasp::apps::BenchOptions bench_options;
  CLI::App* bench = grasp::apps::AddBenchCommand(app, &bench_options);
  for (int i = 0; i < argc; ++i) {
    bench_options.command_line += (i ? " " : "") + std::string(argv[i]);
  }
  grasp::apps::ReportCommandOptions report_options;
  CLI::App* report = grasp::apps::AddReportCommand(app, &report_options);
  grasp::apps::ValidateCommandOptions validate_options;
  CLI::App* validate = grasp::apps::AddValidateCommand(app, &validate_options);
  grasp::apps::GripperCommandOptions gripper_options;
  const auto [gripper_check, gripper_show] = grasp::apps::AddGripperCommands(app, &gripper_options);
  grasp::apps::SceneCommandOptions scene_options;
  CLI::App* scene_generate = grasp::apps::AddSceneCommand(app, &scene_options);
  grasp::apps::HelpCommandOptions help_options;
  CLI::App* help = grasp::apps::AddHelpCommand(app, &help_options);

  // an unknown command gets its own message (CLI11 would say a subcommand is required)
  bool known = argc < 2 || argv[1][0] == '-';
  for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->check_name(argv[1]);
  if (!known) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    const std::string nearest = grasp::apps::Nearest(argv[1], names);
    std::cerr << "grasp: error: unknown command '" << grasp::apps::OneLine(argv[1]) << "'"
              << (nearest.empty() ? "" : " (did you mean '" + nearest + "'?)")
              << " (see 'grasp --help')" << std::endl;
    return 2;
  }

  // parse; help and version exit 0, every parse error is one line and exit code 2
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (eval->parsed()) return grasp::apps::RunEval(eval_options);
  if (plan->parsed()) return grasp::apps::RunPlan(plan_options);
  if (db_build->parsed()) return grasp::apps::RunDbBuild(db_build_options);
  if (db->parsed()) {
    const int code = grasp::apps::RunDb(db_options);
    return code >= 0 ? code : 2;
  }
  if (bench->parsed()) return grasp::apps::RunBench(bench_options);
  if (report->parsed()) return grasp::apps::RunReport(report_options);
  if (validate->parsed()) return grasp::apps::RunValidate(validate_options);
  if (gripper_check->parsed()) return grasp::apps::RunGripperCheck(gripper_options);
  if (gripper_show->parsed()) return grasp::apps::RunGripperShow(gripper_options);
  if (scene_generate->parsed()) return grasp::apps::RunSceneGenerate(scene_options);
  if (help->parsed()) return grasp::apps::RunHelp(app, help_options);
  return 2;
}
