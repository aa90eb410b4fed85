#pragma once
// The constraints markups-schema-v1.0.3.json states (required members, types,
// enums, array sizes, ranges), checked in C++ so the tests need no JSON-schema
// library. Returns an empty string when the document passes, else the first
// violation with its JSON path.
#include "Json.h"

#include <cmath>
#include <initializer_list>
#include <string>

namespace fctest {

namespace detail {
inline bool OneOf(const std::string& value, std::initializer_list<const char*> allowed)
{
  for (const char* a : allowed) { if (value == a) { return true; } }
  return false;
}

inline std::string NumberArray(const fc::JsonValue* v, const std::string& where, size_t minItems, size_t maxItems,
  double minimum = -INFINITY, double maximum = INFINITY)
{
  if (!v) { return ""; }
  if (!v->IsArray() || v->Size() < minItems || v->Size() > maxItems) { return where + ": array of the wrong size"; }
  for (const fc::JsonValue& item : v->AsArray())
  {
    if (!item.IsNumber()) { return where + ": item is not a number"; }
    if (item.AsNumber() < minimum || item.AsNumber() > maximum) { return where + ": item out of range"; }
  }
  return "";
}

inline std::string Type(const fc::JsonValue* v, const std::string& where, fc::JsonValue::Type type)
{
  return (v && v->GetType() != type) ? where + ": wrong type" : "";
}

inline std::string CodedOrString(const fc::JsonValue* v, const std::string& where, std::initializer_list<const char*> allowed)
{
  if (!v) { return ""; }
  if (v->IsString())
  {
    return (allowed.size() == 0 || OneOf(v->AsString(), allowed)) ? "" : where + ": value not in the enum";
  }
  if (v->IsArray() && v->Size() == 3)
  {
    for (const fc::JsonValue& item : v->AsArray()) { if (!item.IsString()) { return where + ": code item not a string"; } }
    return "";
  }
  return where + ": neither a string nor a 3-string code";
}
} // namespace detail

#define FC_SCHEMA(expr) do { const std::string fcProblem = (expr); if (!fcProblem.empty()) { return fcProblem; } } while (0)

inline std::string CheckMarkupsSchema(const fc::JsonValue& doc)
{
  using T = fc::JsonValue::Type;
  using namespace detail;
  if (!doc.IsObject()) { return "$: not an object"; }
  if (!doc.Find("@schema") || !doc.Find("markups")) { return "$: missing required @schema or markups"; }
  FC_SCHEMA(Type(doc.Find("@schema"), "$.@schema", T::String));
  FC_SCHEMA(Type(doc.Find("markups"), "$.markups", T::Array));
  for (size_t k = 0; k < doc.Find("markups")->Size(); ++k)
  {
    const fc::JsonValue& m = doc.Find("markups")->AsArray()[k];
    const std::string w = "$.markups[" + std::to_string(k) + "]";
    if (!m.IsObject()) { return w + ": not an object"; }
    const fc::JsonValue* type = m.Find("type");
    if (!type || !type->IsString()) { return w + ".type: required string"; }
    if (!OneOf(type->AsString(), { "Fiducial", "Line", "Angle", "Curve", "ClosedCurve", "Plane", "ROI" })) { return w + ".type: not in the enum"; }
    FC_SCHEMA(Type(m.Find("name"), w + ".name", T::String));
    if (const fc::JsonValue* cs = m.Find("coordinateSystem"))
    {
      if (!cs->IsString() || !OneOf(cs->AsString(), { "LPS", "RAS" })) { return w + ".coordinateSystem: not in the enum"; }
    }
    FC_SCHEMA(CodedOrString(m.Find("coordinateUnits"), w + ".coordinateUnits", { "mm", "um" }));
    for (const char* key : { "locked", "fixedNumberOfControlPoints" }) { FC_SCHEMA(Type(m.Find(key), w + "." + key, T::Bool)); }
    for (const char* key : { "labelFormat", "roiType", "planeType", "sizeMode" }) { FC_SCHEMA(Type(m.Find(key), w + "." + key, T::String)); }
    FC_SCHEMA(NumberArray(m.Find("center"), w + ".center", 3, 3));
    FC_SCHEMA(NumberArray(m.Find("normal"), w + ".normal", 3, 3));
    FC_SCHEMA(NumberArray(m.Find("size"), w + ".size", 3, 3));
    FC_SCHEMA(NumberArray(m.Find("orientation"), w + ".orientation", 9, 9));
    FC_SCHEMA(NumberArray(m.Find("objectToBase"), w + ".objectToBase", 16, 16));
    FC_SCHEMA(NumberArray(m.Find("baseToNode"), w + ".baseToNode", 16, 16));
    if (const fc::JsonValue* cps = m.Find("controlPoints"))
    {
      if (!cps->IsArray()) { return w + ".controlPoints: not an array"; }
      for (size_t i = 0; i < cps->Size(); ++i)
      {
        const fc::JsonValue& p = cps->AsArray()[i];
        const std::string pw = w + ".controlPoints[" + std::to_string(i) + "]";
        if (!p.IsObject()) { return pw + ": not an object"; }
        for (const char* key : { "id", "label", "description", "associatedNodeID" }) { FC_SCHEMA(Type(p.Find(key), pw + "." + key, T::String)); }
        FC_SCHEMA(NumberArray(p.Find("position"), pw + ".position", 3, 3));
        FC_SCHEMA(NumberArray(p.Find("orientation"), pw + ".orientation", 9, 9));
        for (const char* key : { "selected", "locked", "visibility" }) { FC_SCHEMA(Type(p.Find(key), pw + "." + key, T::Bool)); }
        if (const fc::JsonValue* s = p.Find("positionStatus"))
        {
          if (!s->IsString() || !OneOf(s->AsString(), { "undefined", "preview", "defined" })) { return pw + ".positionStatus: not in the enum"; }
        }
      }
    }
    if (const fc::JsonValue* d = m.Find("display"))
    {
      if (!d->IsObject()) { return w + ".display: not an object"; }
      const std::string dw = w + ".display";
      for (const char* key : { "visibility", "propertiesLabelVisibility", "pointLabelsVisibility", "useGlyphScale", "sliceProjection",
             "sliceProjectionUseFiducialColor", "sliceProjectionOutlinedBehindSlicePlane", "handlesInteractive",
             "translationHandleVisibility", "rotationHandleVisibility", "scaleHandleVisibility" })
      {
        FC_SCHEMA(Type(d->Find(key), dw + "." + key, T::Bool));
      }
      for (const char* key : { "opacity", "sliceProjectionOpacity" })
      {
        const fc::JsonValue* v = d->Find(key);
        if (v && (!v->IsNumber() || v->AsNumber() < 0 || v->AsNumber() > 1)) { return dw + "." + key + ": not a number in [0, 1]"; }
      }
      for (const char* key : { "textScale", "glyphScale", "glyphSize", "lineThickness", "lineColorFadingStart", "lineColorFadingEnd" })
      {
        const fc::JsonValue* v = d->Find(key);
        if (v && (!v->IsNumber() || v->AsNumber() < 0)) { return dw + "." + key + ": not a number >= 0"; }
      }
      for (const char* key : { "lineColorFadingSaturation", "lineColorFadingHueOffset" }) { FC_SCHEMA(Type(d->Find(key), dw + "." + key, T::Number)); }
      for (const char* key : { "color", "selectedColor", "activeColor", "sliceProjectionColor" }) { FC_SCHEMA(NumberArray(d->Find(key), dw + "." + key, 3, 3, 0.0, 1.0)); }
      if (const fc::JsonValue* g = d->Find("glyphType"))
      {
        if (!g->IsString() || !OneOf(g->AsString(), { "Vertex2D", "Dash2D", "Cross2D", "ThickCross2D", "Triangle2D", "Square2D",
              "Circle2D", "Diamond2D", "Arrow2D", "ThickArrow2D", "HookedArrow2D", "StarBurst2D", "Sphere3D", "Diamond3D" }))
        {
          return dw + ".glyphType: not in the enum";
        }
      }
      if (const fc::JsonValue* s = d->Find("snapMode"))
      {
        if (!s->IsString() || !OneOf(s->AsString(), { "unconstrained", "toVisibleSurface" })) { return dw + ".snapMode: not in the enum"; }
      }
    }
    if (const fc::JsonValue* ms = m.Find("measurements"))
    {
      if (!ms->IsArray()) { return w + ".measurements: not an array"; }
      for (size_t i = 0; i < ms->Size(); ++i)
      {
        const fc::JsonValue& me = ms->AsArray()[i];
        const std::string mw = w + ".measurements[" + std::to_string(i) + "]";
        if (!me.IsObject()) { return mw + ": not an object"; }
        for (const char* key : { "name", "description", "printFormat" }) { FC_SCHEMA(Type(me.Find(key), mw + "." + key, T::String)); }
        FC_SCHEMA(Type(me.Find("enabled"), mw + ".enabled", T::Bool));
        FC_SCHEMA(Type(me.Find("value"), mw + ".value", T::Number));
        FC_SCHEMA(CodedOrString(me.Find("units"), mw + ".units", {}));
        for (const char* key : { "quantityCode", "derivationCode", "methodCode" }) { FC_SCHEMA(CodedOrString(me.Find(key), mw + "." + key, {})); }
        FC_SCHEMA(NumberArray(me.Find("controlPointValues"), mw + ".controlPointValues", 0, SIZE_MAX));
      }
    }
  }
  return "";
}

#undef FC_SCHEMA

} // namespace fctest
