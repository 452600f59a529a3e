// SuiteRegistry: the table of suites by name (`porebench suite NAME`), and which suites make up
// `porebench suite quick`. To add a suite: write harness/suites/<Name>Suite.cpp with a factory,
// declare it in harness/suites/Suites.hpp, add one row below; add its name to quickSuiteParts()
// if its --quick cases belong in the quick report.
#include "harness/Suite.hpp"
#include "harness/suites/Suites.hpp"

namespace harness {

const std::map<std::string, SuiteFactory>& suiteRegistry() {
  static const std::map<std::string, SuiteFactory> registry = {
      {"quick", makeQuickSuite},
      {"all", makeAllSuite},
      {"dem", makeDemSuite},
      {"permeability", makePermeabilitySuite},
      {"cost", makeCostSuite},
      {"drag", makeDragSuite},
      {"bed", makeBedSuite},
      {"stability", makeStabilitySuite},
      {"periodic-cell", makePeriodicCellSuite},
      {"expanded-bed", makeExpandedBedSuite},
  };
  return registry;
}

const std::vector<std::string>& quickSuiteParts() {
  static const std::vector<std::string> parts = {"dem",          "periodic-cell", "bed",         "stability",
                                                 "permeability", "cost",          "expanded-bed"};
  return parts;
}

} // namespace harness
