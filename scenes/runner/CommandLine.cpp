#include "CommandLine.hpp"

#include <cstdio>
#include <iostream>

namespace sph::scenes {

int parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::string message = e.what();
    for (auto& c : message)
      if (c == '\n') c = ' ';
    return reportBadInput(app.get_name(), message);
  }
  return -1;
}

int reportBadInput(const std::string& scene, const std::string& message) {
  std::cerr << scene << ": error: " << message << "\n";
  return kExitBadInput;
}

int reportBlowUp(const std::string& scene, unsigned long long step, double time, const std::string& check,
                 const std::string& message) {
  std::fprintf(stderr, "%s: blow-up at step %llu (t = %.5g s): %s: %s\n", scene.c_str(), step, time, check.c_str(),
               message.c_str());
  return kExitBlowUp;
}

}  // namespace sph::scenes
