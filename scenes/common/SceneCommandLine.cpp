#include "SceneCommandLine.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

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

namespace {

/// "0.020" -> "0.02" (the shortest text that reads back as the same
/// double); words stay as they are.
std::string normalizedToken(const std::string& token) {
  try {
    std::size_t used = 0;
    const double value = std::stod(token, &used);
    if (used == token.size()) {
      char text[40];
      const auto end = std::to_chars(text, text + sizeof(text), value).ptr;
      return std::string(text, end);
    }
  } catch (...) {
  }
  return token;
}

/// Splits CLI11's values and default strings ("[1,1,1]", "0.5") into tokens.
void appendTokens(const std::string& text, std::vector<std::string>& out) {
  std::string cleaned = text;
  for (char& c : cleaned)
    if (c == '[' || c == ']' || c == ',') c = ' ';
  std::istringstream in(cleaned);
  for (std::string token; in >> token;) out.push_back(normalizedToken(token));
}

}  // namespace

std::string parameterRecord(const CLI::App& app) {
  static const std::set<std::string> runControl{"--help",           "--threads",    "--end-time",
                                                "--max-steps",      "--out",        "--no-output",
                                                "--write-boundary", "--resume",     "--checkpoint-every",
                                                "--state-digest"};
  std::vector<std::string> lines;
  for (const CLI::Option* option : app.get_options()) {
    const std::string name = option->get_name();
    if (runControl.contains(name)) continue;
    std::vector<std::string> tokens;
    if (option->count() > 0)
      for (const std::string& result : option->results()) appendTokens(result, tokens);
    else
      appendTokens(option->get_default_str(), tokens);
    std::string line = name;
    if (tokens.empty()) line += " (default)";
    for (const std::string& token : tokens) line += " " + token;
    lines.push_back(line);
  }
  std::sort(lines.begin(), lines.end());
  std::string record;
  for (const std::string& line : lines) record += line + "\n";
  return record;
}

namespace {
CLI::Validator numberCheck(const std::string& name, bool allowZero) {
  return CLI::Validator(
      [allowZero](std::string& text) -> std::string {
        double value = 0;
        try {
          std::size_t used = 0;
          value = std::stod(text, &used);
          if (used != text.size()) return "'" + text + "' is not a number";
        } catch (...) {
          return "'" + text + "' is not a number";
        }
        if (!std::isfinite(value) || value < 0 || (!allowZero && value == 0))
          return text + " is out of range; accepted: " + (allowZero ? "[0, inf)" : "(0, inf)");
        return {};
      },
      allowZero ? "NUMBER >= 0" : "NUMBER > 0", name);
}
}  // namespace

CLI::Validator positive() { return numberCheck("positive", false); }
CLI::Validator nonNegative() { return numberCheck("non-negative", true); }

}  // namespace sph::scenes
