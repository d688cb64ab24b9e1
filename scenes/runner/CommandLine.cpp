#include "CommandLine.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>
#include <vector>

namespace sph::scenes {

namespace {

/// Levenshtein distance: insertions, deletions and substitutions.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// "--name" for "--name=value".
std::string flagPart(const std::string& word) { return word.substr(0, word.find('=')); }

/// "unknown flag --dxx (did you mean --dx?)" for CLI11's "The following
/// arguments were not expected: ...", which stays when no flag is among them.
std::string withSuggestions(const CLI::App& app, const CLI::ExtrasError& error) {
  std::string flags;
  for (const std::string& word : app.remaining()) {
    if (word.rfind('-', 0) != 0 || word.size() < 2 || std::isdigit(static_cast<unsigned char>(word[1]))) continue;
    flags += (flags.empty() ? "" : ", ") + flagPart(word);
    if (const std::string near = nearestFlag(app, flagPart(word)); !near.empty())
      flags += " (did you mean " + near + "?)";
  }
  if (flags.empty()) return error.what();
  return "unknown flag " + flags + "; --help lists them";
}

}  // namespace

std::string nearestFlag(const CLI::App& app, const std::string& typed) {
  std::string best;
  std::size_t bestDistance = std::max<std::size_t>(2, typed.size() / 3) + 1;
  for (const CLI::Option* option : app.get_options()) {
    for (const std::string& name : option->get_lnames()) {
      const std::string flag = "--" + name;
      const std::size_t d = editDistance(typed, flag);
      if (d < bestDistance) {
        bestDistance = d;
        best = flag;
      }
    }
  }
  return best;
}

int parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ExtrasError& e) {
    std::string message = withSuggestions(app, e);
    for (auto& c : message)
      if (c == '\n') c = ' ';
    return reportBadInput(app.get_name(), message);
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

int reportRunError(const std::string& scene, const std::string& message) {
  std::cerr << scene << ": error: " << message << "\n";
  return kExitRunError;
}

int reportBlowUp(const std::string& scene, unsigned long long step, double time, const std::string& check,
                 const std::string& message) {
  std::fprintf(stderr, "%s: blow-up at step %llu (t = %.5g s): %s: %s\n", scene.c_str(), step, time, check.c_str(),
               message.c_str());
  return kExitBlowUp;
}

}  // namespace sph::scenes
