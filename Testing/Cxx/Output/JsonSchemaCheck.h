#pragma once
// A JSON Schema validator for the subset the project's schemas use: type
// (one name or a list; "integer" is a number without a fraction), const,
// enum, required, properties, additionalProperties: false, items, minItems,
// maxItems, minimum, exclusiveMinimum, and "$ref": "#/$defs/NAME".
// Anything else in a schema is an error, so a schema cannot silently use a
// keyword this checker would ignore.
#include "Json.h"

#include <cmath>
#include <string>
#include <vector>

namespace fctest {

class JsonSchemaCheck {
public:
  explicit JsonSchemaCheck(const fc::JsonValue& root) : Root(root) {}

  // Errors as "path: what is wrong"; empty when the document is valid.
  std::vector<std::string> Validate(const fc::JsonValue& document)
  {
    this->Errors.clear();
    this->Check(this->Root, document, "$");
    return this->Errors;
  }

private:
  const fc::JsonValue& Root;
  std::vector<std::string> Errors;

  static bool Equal(const fc::JsonValue& a, const fc::JsonValue& b)
  {
    if (a.GetType() != b.GetType()) return false;
    switch (a.GetType())
    {
      case fc::JsonValue::Type::Null: return true;
      case fc::JsonValue::Type::Bool: return a.AsBool() == b.AsBool();
      case fc::JsonValue::Type::Number: return a.AsNumber() == b.AsNumber();
      case fc::JsonValue::Type::String: return a.AsString() == b.AsString();
      default: return fc::FormatJson(a, -1) == fc::FormatJson(b, -1);
    }
  }

  static bool HasType(const fc::JsonValue& v, const std::string& type)
  {
    if (type == "null") return v.IsNull();
    if (type == "boolean") return v.IsBool();
    if (type == "number") return v.IsNumber();
    if (type == "integer") return v.IsNumber() && std::floor(v.AsNumber()) == v.AsNumber();
    if (type == "string") return v.IsString();
    if (type == "array") return v.IsArray();
    if (type == "object") return v.IsObject();
    return false;
  }

  void Fail(const std::string& path, const std::string& message) { this->Errors.push_back(path + ": " + message); }

  void Check(const fc::JsonValue& schema, const fc::JsonValue& v, const std::string& path)
  {
    if (!schema.IsObject())
    {
      this->Fail(path, "schema is not an object");
      return;
    }
    for (const fc::JsonValue::Member& keyword : schema.AsObject())
    {
      const std::string& key = keyword.first;
      const fc::JsonValue& arg = keyword.second;
      if (key == "$schema" || key == "$id" || key == "title" || key == "description" || key == "$defs") continue;
      if (key == "$ref")
      {
        const std::string prefix = "#/$defs/";
        const fc::JsonValue* defs = this->Root.Find("$defs");
        const fc::JsonValue* target = arg.IsString() && arg.AsString().rfind(prefix, 0) == 0 && defs
          ? defs->Find(arg.AsString().substr(prefix.size())) : nullptr;
        if (!target) { this->Fail(path, "unresolved $ref"); continue; }
        this->Check(*target, v, path);
      }
      else if (key == "type")
      {
        bool ok = false;
        if (arg.IsString()) ok = HasType(v, arg.AsString());
        else for (const fc::JsonValue& t : arg.AsArray()) ok = ok || HasType(v, t.AsString());
        if (!ok) this->Fail(path, "wrong type (" + fc::FormatJson(arg, -1) + " expected)");
      }
      else if (key == "const") { if (!Equal(arg, v)) this->Fail(path, "is not " + fc::FormatJson(arg, -1)); }
      else if (key == "enum")
      {
        bool ok = false;
        for (const fc::JsonValue& e : arg.AsArray()) ok = ok || Equal(e, v);
        if (!ok) this->Fail(path, "is none of " + fc::FormatJson(arg, -1));
      }
      else if (key == "required")
      {
        for (const fc::JsonValue& name : arg.AsArray())
          if (v.IsObject() && !v.Find(name.AsString())) this->Fail(path, "lacks \"" + name.AsString() + "\"");
      }
      else if (key == "properties")
      {
        if (!v.IsObject()) continue;
        for (const fc::JsonValue::Member& p : arg.AsObject())
          if (const fc::JsonValue* member = v.Find(p.first)) this->Check(p.second, *member, path + "." + p.first);
      }
      else if (key == "additionalProperties")
      {
        if (!arg.IsBool() || arg.AsBool() || !v.IsObject()) continue;
        const fc::JsonValue* properties = schema.Find("properties");
        for (const fc::JsonValue::Member& m : v.AsObject())
          if (!properties || !properties->Find(m.first)) this->Fail(path, "has unexpected \"" + m.first + "\"");
      }
      else if (key == "items")
      {
        if (!v.IsArray()) continue;
        for (size_t i = 0; i < v.Size(); ++i) this->Check(arg, v.AsArray()[i], path + "[" + std::to_string(i) + "]");
      }
      else if (key == "minItems") { if (v.IsArray() && v.Size() < arg.AsNumber()) this->Fail(path, "too few items"); }
      else if (key == "maxItems") { if (v.IsArray() && v.Size() > arg.AsNumber()) this->Fail(path, "too many items"); }
      else if (key == "minimum") { if (v.IsNumber() && v.AsNumber() < arg.AsNumber()) this->Fail(path, "below minimum"); }
      else if (key == "exclusiveMinimum")
      {
        if (v.IsNumber() && v.AsNumber() <= arg.AsNumber()) this->Fail(path, "not above exclusiveMinimum");
      }
      else this->Fail(path, "schema keyword \"" + key + "\" is not supported by this checker");
    }
  }
};

} // namespace fctest
