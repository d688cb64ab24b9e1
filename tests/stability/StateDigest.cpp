// sph_state_digest SCENE [scene flags]: runs a scene of the catalog without
// writing files and prints the digest of its final state (fluid by particle
// id, bodies, probe rows; sph/StateDigest.hpp). Two builds that print the
// same digest for the same flags computed the same results bit for bit:
// tests/stability/state-digests.txt holds the digests recorded before the
// step was staged and the scenes became declarations.

#include <cstdio>
#include <string>
#include <vector>

#include "SceneApplication.hpp"
#include "SceneCatalog.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || !sph::scenes::makeScene(argv[1])) {
    std::fprintf(stderr, "usage: sph_state_digest SCENE [scene flags]; scenes:");
    for (const auto& entry : sph::scenes::sceneCatalog()) std::fprintf(stderr, " %s", std::string(entry.name).c_str());
    std::fprintf(stderr, "\n");
    return 2;
  }
  auto scene = sph::scenes::makeScene(argv[1]);
  std::vector<std::string> words(argv + 2, argv + argc);
  words.insert(words.begin(), argv[1]);
  words.push_back("--no-output");
  words.push_back("--state-digest");
  std::vector<char*> args;
  for (std::string& word : words) args.push_back(word.data());
  return sph::scenes::runScene(*scene, static_cast<int>(args.size()), args.data());
}
