// navbox-wcet-check-report FILE: applies check_wcet_report() to a navbox-wcet
// JSON report; exit status 0 when it passes, 1 when it does not.
#include <cstdio>
#include <exception>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/wcet/wcet_report_check.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: navbox-wcet-check-report FILE (a navbox-wcet --json report)\n");
    return 2;
  }
  try {
    std::ifstream file(argv[1]);
    if (!file) throw std::runtime_error(std::string("cannot read ") + argv[1]);
    const nlohmann::json report = nlohmann::json::parse(file);
    navbox::wcet::check_wcet_report(report);
    std::printf("navbox-wcet JSON complete; worst cycle %g us\n", report.at("worst_cycle_us").get<double>());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "navbox-wcet-check-report %s: %s\n", argv[1], e.what());
    return 1;
  }
}
