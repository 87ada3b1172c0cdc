// The house rules, checked on the source tree:
// - Layers. geometry/ and kinematics/ are one CMake library per folder; each links the layers it may
//   use (CMakeLists.txt, surfcap_layer). Every #include "geometry/..." or "kinematics/..." in those
//   folders must name its own folder or one its library links, directly or through another layer;
//   neither top folder may include pipeline/, tools/ or tests/ (they know nothing of files).
// - Size. No source file outside tests/ over 500 lines unless its opening comment says why
//   ("longer than 500 lines because ..."), and no function outside tests/ over 100 lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Layer {
  std::string folder;             // e.g. geometry/fit
  std::vector<std::string> uses;  // CMake targets it links PUBLIC
};

// layers.txt: "target folder uses..." per line, '#' starts a comment.
std::map<std::string, Layer> ReadLayers(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::map<std::string, Layer> layers;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string target;
    Layer layer;
    words >> target >> layer.folder;
    for (std::string use; words >> use;) layer.uses.push_back(use);
    layers[target] = layer;
  }
  return layers;
}

// The folders a layer may include: its own and those of every layer it links, transitively.
std::set<std::string> AllowedFolders(const std::map<std::string, Layer>& layers, const std::string& target) {
  std::set<std::string> allowed;
  std::vector<std::string> todo{target};
  std::set<std::string> seen;
  while (!todo.empty()) {
    const std::string t = todo.back();
    todo.pop_back();
    if (!seen.insert(t).second) continue;
    const auto it = layers.find(t);
    if (it == layers.end()) continue;  // not a layer (Eigen3::Eigen, TBB::tbb)
    allowed.insert(it->second.folder);
    for (const std::string& use : it->second.uses) todo.push_back(use);
  }
  return allowed;
}

std::vector<std::string> Lines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool IsSource(const fs::path& p) { return p.extension() == ".cc" || p.extension() == ".h"; }

// Source files below `top` (relative to the source tree), sorted.
std::vector<std::string> SourcesUnder(const std::string& top) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(SURFCAP_SOURCE_DIR) / top)) {
    if (entry.is_regular_file() && IsSource(entry.path())) {
      files.push_back(fs::relative(entry.path(), SURFCAP_SOURCE_DIR).generic_string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The quoted includes of a file.
std::vector<std::string> QuotedIncludes(const std::string& file) {
  std::vector<std::string> includes;
  for (const std::string& line : Lines(fs::path(SURFCAP_SOURCE_DIR) / file)) {
    const size_t hash = line.find_first_not_of(" \t");
    if (hash == std::string::npos || line.compare(hash, 8, "#include") != 0) continue;
    const size_t open = line.find('"');
    const size_t close = open == std::string::npos ? open : line.find('"', open + 1);
    if (close != std::string::npos) includes.push_back(line.substr(open + 1, close - open - 1));
  }
  return includes;
}

TEST(Layers, EveryIncludeIsOfALayerTheFolderLinks) {
  const auto layers = ReadLayers(SURFCAP_LAYERS_FILE);
  ASSERT_GE(layers.size(), 6u);
  std::map<std::string, std::string> target_of_folder;
  for (const auto& [target, layer] : layers) target_of_folder[layer.folder] = target;
  int checked = 0;
  for (const std::string top : {"geometry", "kinematics"}) {
    for (const std::string& file : SourcesUnder(top)) {
      const std::string folder = fs::path(file).parent_path().generic_string();
      ASSERT_TRUE(target_of_folder.count(folder)) << file << " is not in a layer's folder";
      const std::set<std::string> allowed = AllowedFolders(layers, target_of_folder[folder]);
      for (const std::string& include : QuotedIncludes(file)) {
        const std::string included_folder = fs::path(include).parent_path().generic_string();
        for (const std::string forbidden : {"pipeline", "tools", "tests"}) {
          EXPECT_NE(include.rfind(forbidden + "/", 0), 0u) << file << " includes " << include;
        }
        if (include.rfind("geometry/", 0) != 0 && include.rfind("kinematics/", 0) != 0) continue;
        EXPECT_TRUE(allowed.count(included_folder))
            << file << " includes " << include << ", but " << target_of_folder[folder] << " does not link "
            << (target_of_folder.count(included_folder) ? target_of_folder[included_folder] : included_folder);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(Layers, AllowedFoldersFollowTheLinksTransitively) {
  const std::map<std::string, Layer> layers{{"a", {"x/a", {}}}, {"b", {"x/b", {"a", "Eigen3::Eigen"}}},
                                            {"c", {"x/c", {"b"}}}};
  EXPECT_EQ(AllowedFolders(layers, "c"), (std::set<std::string>{"x/a", "x/b", "x/c"}));
  EXPECT_EQ(AllowedFolders(layers, "a"), (std::set<std::string>{"x/a"}));
}

// Code with comments, string and character literals blanked (newlines kept).
std::string CodeOnly(const std::string& text) {
  std::string out = text;
  enum { kCode, kLine, kBlock, kString, kChar } state = kCode;
  for (size_t i = 0; i < out.size(); ++i) {
    const char c = out[i], next = i + 1 < out.size() ? out[i + 1] : '\0';
    switch (state) {
      case kCode:
        if (c == '/' && next == '/') state = kLine;
        else if (c == '/' && next == '*') state = kBlock;
        else if (c == '"') state = kString;
        else if (c == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(out[i - 1])))) state = kChar;
        else continue;
        out[i] = ' ';
        break;
      case kLine:
        if (c == '\n') state = kCode;
        else out[i] = ' ';
        break;
      case kBlock:
        if (c == '*' && next == '/') out[i + 1] = ' ', state = kCode;
        if (c != '\n') out[i] = ' ';
        break;
      case kString:
      case kChar:
        if (c == '\\') out[i] = ' ', out[i + 1] = out[i + 1] == '\n' ? '\n' : ' ', ++i;
        else if (c == (state == kString ? '"' : '\'')) out[i] = ' ', state = kCode;
        else if (c != '\n') out[i] = ' ';
        break;
    }
  }
  // Preprocessor lines (and their continuations) are not code either.
  bool directive = false;
  for (size_t i = 0, line_start = 0; i <= out.size(); ++i) {
    if (i < out.size() && out[i] != '\n') continue;
    const size_t first = out.find_first_not_of(" \t", line_start);
    const bool continued = i > line_start && out[i - 1] == '\\';
    if (directive || (first < i && out[first] == '#')) {
      for (size_t j = line_start; j < i; ++j) out[j] = ' ';
      directive = continued;
    }
    line_start = i + 1;
  }
  return out;
}

struct FunctionSpan {
  int first_line = 0, lines = 0;
};

// Functions defined at namespace scope: a '{' outside any other brace but a namespace's, whose
// statement has a parameter list and is not a type or an initialiser. Lines from the statement's
// first line to the closing brace.
std::vector<FunctionSpan> NamespaceScopeFunctions(const std::string& text) {
  const std::string code = CodeOnly(text);
  std::vector<FunctionSpan> functions;
  std::vector<bool> transparent;  // per open brace: a namespace's (or extern "C")
  size_t statement_start = 0;
  int line = 1, statement_line = 1, function_depth = -1;
  FunctionSpan current;
  auto outside_others = [&] {
    for (bool t : transparent) {
      if (!t) return false;
    }
    return true;
  };
  for (size_t i = 0; i < code.size(); ++i) {
    const char c = code[i];
    if (c == '\n') ++line;
    if (c == ';' || c == '{' || c == '}') {
      if (c == '{') {
        std::string head = code.substr(statement_start, i - statement_start);
        const size_t first = head.find_first_not_of(" \t\n");
        head = first == std::string::npos ? "" : head.substr(first);
        const bool is_namespace = head.rfind("namespace", 0) == 0 || head.rfind("extern", 0) == 0;
        const bool is_type = head.rfind("struct", 0) == 0 || head.rfind("class", 0) == 0 ||
                             head.rfind("enum", 0) == 0 || head.rfind("union", 0) == 0;
        const size_t last = head.find_last_not_of(" \t\n");
        const bool is_initialiser = last == std::string::npos || head[last] == '=';
        if (outside_others() && function_depth < 0 && !is_namespace && !is_type && !is_initialiser &&
            head.find('(') != std::string::npos) {
          function_depth = static_cast<int>(transparent.size());
          current.first_line = statement_line;
        }
        transparent.push_back(is_namespace);
      } else if (c == '}') {
        if (!transparent.empty()) transparent.pop_back();
        if (function_depth == static_cast<int>(transparent.size())) {
          current.lines = line - current.first_line + 1;
          functions.push_back(current);
          function_depth = -1;
        }
      }
      statement_start = i + 1;
      statement_line = line;
      // The statement starts on the next non-blank line.
      size_t j = i + 1;
      while (j < code.size() && (code[j] == ' ' || code[j] == '\t' || code[j] == '\n')) {
        if (code[j] == '\n') ++statement_line;
        ++j;
      }
    }
  }
  return functions;
}

TEST(HouseRules, FunctionSpansAreFound) {
  const std::string text =
      "namespace a {\n"
      "struct S { int f() { return 1; } };\n"
      "int g(int x) {\n"
      "  if (x) { return '}'; }  // }\n"
      "  return 0;\n"
      "}\n"
      "const int k[] = {1, 2};\n"
      "#if defined(X) && (Y)\n"
      "#endif\n"
      "}  // namespace a\n";
  const auto functions = NamespaceScopeFunctions(text);
  ASSERT_EQ(functions.size(), 1u);
  EXPECT_EQ(functions[0].first_line, 3);
  EXPECT_EQ(functions[0].lines, 4);
}

TEST(HouseRules, NoFunctionOver100LinesNorFileOver500WithoutAReason) {
  int files = 0;
  for (const std::string top : {"geometry", "kinematics", "pipeline", "tools"}) {
    for (const std::string& file : SourcesUnder(top)) {
      const std::vector<std::string> lines = Lines(fs::path(SURFCAP_SOURCE_DIR) / file);
      std::string text;
      for (const std::string& l : lines) text += l + "\n";
      ++files;
      if (lines.size() > 500) {
        const std::string head = text.substr(0, 2000);
        EXPECT_NE(head.find("longer than 500 lines because"), std::string::npos)
            << file << " has " << lines.size() << " lines and no comment at its top saying why";
      }
      for (const FunctionSpan& f : NamespaceScopeFunctions(text)) {
        EXPECT_LE(f.lines, 100) << file << ":" << f.first_line << ": a function of " << f.lines << " lines";
      }
    }
  }
  EXPECT_GT(files, 100);
}

}  // namespace
