// The subcommands of the surfcap program, one file each: Register() declares the subcommand and its
// flags on the program's CLI11 app, Run() does the work once the command line is parsed. No
// algorithm lives here (tools/surfcap.cc only dispatches).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

namespace surfcap::commands {

class Command {
 public:
  virtual ~Command() = default;
  /// Adds the subcommand to `app`.
  virtual void Register(CLI::App& app) = 0;
  /// Before CLI11 parses: what must be read first (analyze: its --config file, which flags override).
  virtual void BeforeParse(int /*argc*/, char** /*argv*/) {}
  /// The subcommand's work; returns the exit code. Throws SurfcapError for what a user can act on.
  virtual int Run(const std::string& command_line) = 0;
  /// The subcommand as registered (null before Register).
  CLI::App* app() const { return app_; }

 protected:
  CLI::App* app_ = nullptr;
};

std::unique_ptr<Command> MakeCurvatureCommand();
std::unique_ptr<Command> MakeAnalyzeCommand();
std::unique_ptr<Command> MakeWorkpieceCommand();
std::unique_ptr<Command> MakeRobotCommand();
std::unique_ptr<Command> MakeBenchCommand();
std::unique_ptr<Command> MakeFacesCommand();
std::unique_ptr<Command> MakePlaceCommand();
std::unique_ptr<Command> MakePathCommand();
std::unique_ptr<Command> MakeCurvatureErrorCommand();

}  // namespace surfcap::commands
