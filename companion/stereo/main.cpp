// navbox-stereo: the companion's stereo command. `run` is the stereo daemon
// (run_command.hpp); `match` computes the disparity of one rectified pair
// with the SGM matcher (match_command.cpp).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "companion/stereo/match_command.hpp"
#include "companion/stereo/run_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"navbox-stereo: dense stereo of the navigation box (SGM, Census 9x7, 8 paths)"};
  app.require_subcommand(1);
  navbox::stereo::MatchCommandOptions match;
  CLI::App* match_cmd = navbox::stereo::add_match_command(app, match);
  navbox::stereo::RunCommandOptions run;
  CLI::App* run_cmd = navbox::stereo::add_run_command(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    std::fputs(
        "run navbox-stereo --help, navbox-stereo run --help or navbox-stereo match --help for the "
        "usage\n",
        stderr);
    return 2;
  }
  if (match_cmd->parsed()) return navbox::stereo::run_match_command(match);
  if (run_cmd->parsed()) return navbox::stereo::run_run_command(run);
  return 2;
}
