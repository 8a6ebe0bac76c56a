// navbox-stereo: the companion's stereo command. `match` computes the
// disparity of one rectified pair with the SGM matcher (match_command.cpp).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "companion/stereo/match_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"navbox-stereo: dense stereo of the navigation box (SGM, Census 9x7, 8 paths)"};
  app.require_subcommand(1);
  navbox::stereo::MatchCommandOptions match;
  CLI::App* match_cmd = navbox::stereo::add_match_command(app, match);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    std::fputs("run navbox-stereo --help or navbox-stereo match --help for the usage\n", stderr);
    return 2;
  }
  if (match_cmd->parsed()) return navbox::stereo::run_match_command(match);
  return 2;
}
