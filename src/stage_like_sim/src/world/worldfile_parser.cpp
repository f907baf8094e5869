// Stage worldfile parser: statements, entities and macros (see worldfile_parser.h).
#include "stage_like_sim/world/worldfile_parser.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

namespace stage_like_sim {
namespace {

struct Macro {
  std::string name, parent;
  size_t body_begin = 0, body_end = 0;  // tokens strictly between the parentheses
  SourceLocation where;
};

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : t_(std::move(tokens)) {}

  void parseInto(Entity& world) { statements(0, t_.size(), world, true); }

 private:
  std::vector<Token> t_;
  std::map<std::string, Macro> macros_;

  const SourceLocation& loc(size_t i) const { return t_[std::min(i, t_.size() - 1)].where; }

  size_t matchingParen(size_t open, size_t end) const {
    int depth = 0;
    for (size_t i = open; i < end; ++i) {
      if (t_[i].type == Token::OpenEntity) ++depth;
      if (t_[i].type == Token::CloseEntity && --depth == 0) return i;
    }
    throw WorldError(loc(open), "missing ')' for the '(' opened here");
  }

  void statements(size_t i, size_t end, Entity& target, bool top) {
    while (i < end) {
      const Token& tok = t_[i];
      if (tok.type != Token::Word) {
        if (tok.type == Token::CloseEntity) throw WorldError(tok.where, "misplaced ')'");
        throw WorldError(tok.where, "syntax error: expected a property or entity name, found '" +
                                        tok.text + "'");
      }
      if (tok.text == "define") {
        if (!top) throw WorldError(tok.where, "'define' is only allowed at the top level");
        if (i + 3 >= end || t_[i + 1].type != Token::Word || t_[i + 2].type != Token::Word ||
            t_[i + 3].type != Token::OpenEntity)
          throw WorldError(tok.where, "syntax error in macro definition (expected define NAME PARENT ( ... ))");
        const size_t close = matchingParen(i + 3, end);
        Macro m{t_[i + 1].text, t_[i + 2].text, i + 4, close, tok.where};
        if (m.name == m.parent) throw WorldError(tok.where, "macro '" + m.name + "' derives from itself");
        // Stage's LookupMacro returns the first definition of a name.
        macros_.emplace(m.name, m);
        i = close + 1;
        continue;
      }
      if (i + 1 >= end) throw WorldError(tok.where, "property '" + tok.text + "' has no value");
      const Token& next = t_[i + 1];
      if (next.type == Token::OpenEntity) {
        const size_t close = matchingParen(i + 1, end);
        target.children.push_back(instantiate(tok.text, tok.where, i + 2, close));
        i = close + 1;
      } else if (next.type == Token::Number || next.type == Token::String) {
        Property p{tok.text, {{next.text, next.type == Token::String, next.where}}, false, tok.where};
        target.properties[tok.text] = p;
        i += 2;
      } else if (next.type == Token::OpenTuple) {
        Property p{tok.text, {}, true, tok.where};
        size_t j = i + 2;
        for (; j < end && t_[j].type != Token::CloseTuple; ++j) {
          if (t_[j].type != Token::Number && t_[j].type != Token::String)
            throw WorldError(t_[j].where, "syntax error in tuple of '" + tok.text + "': unexpected '" +
                                              t_[j].text + "'");
          p.values.push_back({t_[j].text, t_[j].type == Token::String, t_[j].where});
        }
        if (j >= end) throw WorldError(next.where, "missing ']' in tuple of '" + tok.text + "'");
        target.properties[tok.text] = p;
        i = j + 1;
      } else {
        throw WorldError(next.where, "syntax error: '" + tok.text + "' must be followed by a value, a [tuple] or (");
      }
    }
  }

  // Applies the macro chain of `name` to `e` (parents first), as Stage does.
  void applyType(const std::string& name, Entity& e, const SourceLocation& where, int depth) {
    if (depth > 64) throw WorldError(where, "macro recursion too deep while expanding '" + name + "'");
    const auto it = macros_.find(name);
    if (it != macros_.end()) {
      e.macro_chain.push_back(name);
      applyType(it->second.parent, e, it->second.where, depth + 1);
      statements(it->second.body_begin, it->second.body_end, e, false);
      return;
    }
    if (!isKnownStageType(name)) throw WorldError(where, "unknown model type or macro '" + name + "'");
    e.macro_chain.push_back(name);
    e.type = name;
  }

  Entity instantiate(const std::string& name, const SourceLocation& where, size_t begin, size_t end) {
    Entity e;
    e.macro = name;
    e.where = where;
    applyType(name, e, where, 0);
    statements(begin, end, e, false);
    return e;
  }
};

double parseNumber(const PropertyValue& v, const std::string& name) {
  if (v.quoted) throw WorldError(v.where, "property '" + name + "' expects a number, found \"" + v.text + "\"");
  char* endp = nullptr;
  errno = 0;
  const double d = std::strtod(v.text.c_str(), &endp);
  if (endp == v.text.c_str() || *endp != '\0' || errno == ERANGE || !std::isfinite(d))
    throw WorldError(v.where, "property '" + name + "' has a malformed number '" + v.text + "'");
  return d;
}

}  // namespace

bool isKnownStageType(const std::string& type) {
  static const std::set<std::string> kTypes = {
      // simulated or turned into obstacles
      "model", "position", "ranger", "laser", "sensor", "block",
      // Stage models and GUI entities this simulator ignores (with a warning)
      "window", "camera", "blobfinder", "fiducial", "gripper", "actuator", "blinkenlight", "bumper",
      "lightindicator", "wifi", "speech", "loadcell", "puck", "sonar", "ptz", "fiducialfinder",
      "power", "powerpack", "charger", "gui", "audio", "ctrl"};
  return kTypes.count(type) > 0;
}

const Property* Entity::find(const std::string& name) const {
  const auto it = properties.find(name);
  return it == properties.end() ? nullptr : &it->second;
}

double Entity::number(const std::string& name, double fallback) const {
  const Property* p = find(name);
  if (!p) return fallback;
  if (p->values.empty()) throw WorldError(p->where, "property '" + name + "' is empty");
  return parseNumber(p->values.front(), name);
}

int Entity::integer(const std::string& name, int fallback) const {
  const Property* p = find(name);
  if (!p) return fallback;
  const double d = number(name, fallback);
  if (std::floor(d) != d) throw WorldError(p->where, "property '" + name + "' expects an integer");
  return static_cast<int>(d);
}

std::string Entity::string(const std::string& name, const std::string& fallback) const {
  const Property* p = find(name);
  if (!p) return fallback;
  if (p->values.empty()) throw WorldError(p->where, "property '" + name + "' is empty");
  return p->values.front().text;
}

std::vector<double> Entity::tuple(const std::string& name) const {
  std::vector<double> out;
  const Property* p = find(name);
  if (!p) return out;
  for (const auto& v : p->values) out.push_back(parseNumber(v, name));
  return out;
}

SourceLocation Entity::locationOf(const std::string& name) const {
  const Property* p = find(name);
  return p ? p->where : where;
}

bool Entity::isA(const std::string& name) const {
  return std::find(macro_chain.begin(), macro_chain.end(), name) != macro_chain.end();
}

Worldfile parseWorldText(const std::string& text, const std::string& file) {
  Worldfile wf;
  wf.path = file;
  wf.world.type = "world";
  wf.world.macro = "world";
  wf.world.where = {file, 1};
  Parser(tokenizeWorldText(text, file)).parseInto(wf.world);
  return wf;
}

Worldfile parseWorldfile(const std::string& path) {
  Worldfile wf;
  wf.path = path;
  wf.world.type = "world";
  wf.world.macro = "world";
  wf.world.where = {path, 1};
  Parser(tokenizeWorldfile(path)).parseInto(wf.world);
  return wf;
}

}  // namespace stage_like_sim
