// Thousands of random, seeded mutations of the shipped scenes (wrong types, missing and
// unknown keys, non-finite, huge, tiny and negative numbers, garbage formulas, truncated
// JSON): the reader never crashes or hangs, and every scene it rejects is a SceneError whose
// message names the field (or, for text that is not JSON, the parse position).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sphflume/generate.hpp"
#include "sphflume/scene.hpp"

namespace {

using namespace sph;
using nlohmann::json;

std::vector<std::pair<std::string, std::string>> shippedScenes() {  // name, text
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& f : std::filesystem::directory_iterator(SPHFLUME_SCENES)) {
    if (f.path().extension() != ".json") continue;
    std::ifstream in(f.path());
    std::stringstream s;
    s << in.rdbuf();
    out.emplace_back(f.path().filename().string(), s.str());
  }
  std::sort(out.begin(), out.end());  // directory order is not deterministic
  return out;
}

void collectPointers(const json& j, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  out.push_back(at);
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) collectPointers(it.value(), at / it.key(), out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) collectPointers(j[i], at / i, out);
  }
}

class Mutator {
 public:
  explicit Mutator(uint32_t seed) : rng_(seed) {}

  // One mutated scene text and what was done to it.
  std::string mutate(const std::string& text, std::string& what) {
    json j = json::parse(text);
    const int kind = pick(10);
    if (kind == 0) {  // truncated JSON
      const std::string dumped = j.dump();
      const size_t cut = pick(dumped.size());
      what = "truncated at " + std::to_string(cut);
      return dumped.substr(0, cut);
    }
    if (kind == 1) {  // a number token replaced in the text by a non-JSON or overflowing one
      std::string dumped = j.dump();
      const std::vector<std::string> tokens{"NaN", "Infinity", "-Infinity", "1e999", "-1e999", "0x10", "1.2.3"};
      const std::string token = tokens[pick(tokens.size())];
      std::smatch m;
      const std::regex number("-?[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?");
      std::vector<std::pair<size_t, size_t>> spans;
      for (auto it = std::sregex_iterator(dumped.begin(), dumped.end(), number); it != std::sregex_iterator(); ++it)
        spans.emplace_back(size_t(it->position()), size_t(it->length()));
      if (spans.empty()) return dumped;
      const auto [pos, len] = spans[pick(spans.size())];
      what = "number at " + std::to_string(pos) + " -> " + token;
      return dumped.replace(pos, len, token);
    }
    const int count = 1 + int(pick(3));
    for (int k = 0; k < count; ++k) mutateTree(j, what);
    return j.dump();
  }

 private:
  size_t pick(size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(rng_); }

  void mutateTree(json& root, std::string& what) {
    std::vector<json::json_pointer> nodes;
    collectPointers(root, json::json_pointer(), nodes);
    const json::json_pointer at = nodes[pick(nodes.size())];
    json& node = root[at];
    what += (what.empty() ? "" : "; ") + at.to_string() + ": ";
    switch (pick(8)) {
      case 0: {  // wrong type
        const std::vector<json> others{"text", true, nullptr, json::array(), json::object(), 7, json::array({1, 2, 3}), json::array({"a", "b"})};
        node = others[pick(others.size())];
        what += "wrong type " + node.dump();
        break;
      }
      case 1:  // missing
        if (at.empty()) break;
        what += "removed";
        if (root[at.parent_pointer()].is_object()) {
          root[at.parent_pointer()].erase(at.back());
        } else {
          auto& list = root[at.parent_pointer()];
          list.erase(list.begin() + long(std::stoul(at.back())));
        }
        break;
      case 2:  // unknown key: a typo of a known one, or a new name
        if (node.is_object() && !node.empty() && pick(2) == 0) {
          const std::string key = std::next(node.begin(), long(pick(node.size()))).key();
          node[key + "x"] = node[key];
          node.erase(key);
          what += "key '" + key + "' misspelt";
        } else if (node.is_object()) {
          node["no_such_key"] = 1;
          what += "unknown key";
        }
        break;
      case 3:
      case 4: {  // extreme numbers
        const double v = node.is_number() ? node.get<double>() : 1.0;
        const std::vector<double> values{0.0, -v, -1.0, 1e300, -1e300, 1e-300, v * 1e6, v * 1e-6, 1e308, -0.0, 4e9, double(INT64_MAX)};
        node = values[pick(values.size())];
        what += "number " + node.dump();
        break;
      }
      case 5:  // a string of formula characters, or a deeply nested formula
        node = formula();
        what += "string " + node.get<std::string>().substr(0, 40);
        break;
      case 7:  // a solid moved by a formula of t (the shipped scenes' pistons move by a wave)
        if (!root.is_object() || !root.contains("solids") || !root["solids"].is_array() || root["solids"].empty()) break;
        if (json& solid = root["solids"][pick(root["solids"].size())]; solid.is_object())
          solid["motion"] = {{pick(2) ? "x" : "z", formula()}};
        what += "a solid moves by a formula";
        break;
      case 6: {  // an empty or doubled list
        if (!node.is_array()) break;
        if (pick(2) == 0) {
          node = json::array();
          what += "emptied";
        } else if (!node.empty()) {
          node.push_back(node[0]);
          what += "first element repeated";
        }
        break;
      }
    }
  }

  std::string formula() {
    if (pick(4) == 0) {
      const size_t depth = 1 + pick(100000);
      return std::string(depth, '(') + "t" + std::string(pick(2) ? depth : depth / 2, ')');
    }
    const std::string alphabet = "t()+-*/^.0123456789e sincoxpqrtmaxl,";
    std::string s;
    for (size_t n = pick(40); n > 0; --n) s += alphabet[pick(alphabet.size())];
    return s;
  }

  std::mt19937 rng_;
};

// A rejection must say where: a field path or the JSON parse position.
bool namesWhere(const std::string& m) {
  static const std::regex field("scene field '[^']+'");
  static const std::regex parsePosition("is not valid JSON: .*(at line [0-9]+, column [0-9]+|unexpected end of input)");
  return std::regex_search(m, field) || std::regex_search(m, parsePosition);
}

TEST(SceneFuzz, EveryRejectionNamesItsFieldAndNothingCrashes) {
  const auto scenes = shippedScenes();
  ASSERT_GE(scenes.size(), 10u);
  Mutator mutator(20261216);
  const int perScene = 1000;
  long accepted = 0, rejected = 0;
  std::vector<std::string> failures;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& [name, text] : scenes) {
    for (int k = 0; k < perScene; ++k) {
      std::string what;
      const std::string mutated = mutator.mutate(text, what);
      const std::string where = name + " #" + std::to_string(k) + " (" + what + ")";
      try {
        const Scene sc = readSceneText(mutated, {}, name);
        (void)estimateSize(sc);  // what check, run and the plugin do next, before any particle
        ++accepted;
      } catch (const SceneError& e) {
        ++rejected;
        if (!namesWhere(e.what())) failures.push_back(where + ": no field named in: " + e.what());
      } catch (const std::exception& e) {
        failures.push_back(where + ": not a SceneError: " + e.what());
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu scenes x %d mutations: %ld accepted, %ld rejected, %zu bad rejections, %.1f s\n", scenes.size(), perScene,
              accepted, rejected, failures.size(), seconds);
  for (size_t i = 0; i < std::min<size_t>(failures.size(), 40); ++i) std::printf("  %s\n", failures[i].c_str());
  EXPECT_TRUE(failures.empty());
  EXPECT_GT(rejected, 10 * long(scenes.size())) << "the mutations must reach the reader's checks";
  EXPECT_LT(seconds, 30.0);
}

}  // namespace
