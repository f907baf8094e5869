// Parser for Stage worldfiles: properties, entities, and `define NAME PARENT ( ... )`
// macros resolved as Stage resolves them (the parent's body first, then the
// macro's, then the instance's; later values override earlier ones; entities
// nested in a macro body become children of every instance).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "stage_like_sim/world/world_error.h"
#include "stage_like_sim/world/worldfile_tokenizer.h"

namespace stage_like_sim {

struct PropertyValue {
  std::string text;
  bool quoted = false;
  SourceLocation where;
};

struct Property {
  std::string name;
  std::vector<PropertyValue> values;  // one for `name v`, several for `name [ a b c ]`
  bool tuple = false;
  SourceLocation where;
};

struct Entity {
  std::string type;        // Stage base type after macro resolution ("model", "position", ...)
  std::string macro;       // the name used to instantiate it (a macro or the type itself)
  std::vector<std::string> macro_chain;  // instance name first, then every parent macro
  SourceLocation where;    // where it was instantiated
  std::map<std::string, Property> properties;
  std::vector<Entity> children;

  bool has(const std::string& name) const { return properties.count(name) > 0; }
  const Property* find(const std::string& name) const;
  // Typed accessors; they throw WorldError naming the property's location on bad values.
  double number(const std::string& name, double fallback) const;
  int integer(const std::string& name, int fallback) const;
  std::string string(const std::string& name, const std::string& fallback) const;
  std::vector<double> tuple(const std::string& name) const;  // empty if absent
  SourceLocation locationOf(const std::string& name) const;  // property's, or the entity's
  // True if the instance or one of its macros is called `name`.
  bool isA(const std::string& name) const;
};

struct Worldfile {
  Entity world;  // type "world": top-level properties and entities
  std::string path;
};

// Entity types known to Stage 3/4 (anything else is refused, as Stage does).
bool isKnownStageType(const std::string& type);

Worldfile parseWorldfile(const std::string& path);
Worldfile parseWorldText(const std::string& text, const std::string& file);

}  // namespace stage_like_sim
