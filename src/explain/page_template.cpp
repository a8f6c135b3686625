// The template renderer (explain/page_template.h): one pass over the text, sections rendered by
// recursion over their own slice.
#include "explain/page_template.h"

#include <algorithm>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace shadelab {

namespace {

using Json = nlohmann::ordered_json;

struct Renderer {
  std::string_view text;
  const std::string& name;
  std::vector<const Json*> scopes;  // innermost last
  std::string out;

  int lineAt(size_t at) const {
    return 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
  }

  const Json* lookup(const std::string& key) const {
    if (key == ".") return scopes.back();
    for (auto it = scopes.rbegin(); it != scopes.rend(); ++it)
      if ((*it)->is_object() && (*it)->contains(key)) return &(**it)[key];
    return nullptr;
  }

  static bool shown(const Json* v) {
    return v && !v->is_null() && !(v->is_boolean() && !v->get<bool>()) &&
           !(v->is_string() && v->get<std::string>().empty()) && !(v->is_array() && v->empty());
  }

  static std::string toText(const Json& v) {
    if (v.is_string()) return v.get<std::string>();
    if (v.is_null()) return "";
    return v.dump();
  }

  // The index of the `{{/key}}` that closes the section opened before `from`, or npos.
  size_t closing(size_t from, const std::string& key) const {
    int depth = 1;
    for (size_t at = text.find("{{", from); at != std::string::npos; at = text.find("{{", at + 2)) {
      size_t end = text.find("}}", at);
      if (end == std::string::npos) return std::string::npos;
      std::string_view tag = text.substr(at + 2, end - at - 2);
      if ((tag.starts_with('#') || tag.starts_with('^')) && tag.substr(1) == key) ++depth;
      if (tag.starts_with('/') && tag.substr(1) == key && --depth == 0) return at;
    }
    return std::string::npos;
  }

  Result<void> section(size_t begin, size_t end, const Json* value, bool inverted) {
    auto inner = [&](const Json* scope) -> Result<void> {
      Renderer r{text.substr(0, end), name, scopes, {}};
      r.scopes.push_back(scope);
      if (auto done = r.run(begin); !done) return done;
      out += r.out;
      return {};
    };
    if (inverted) return shown(value) ? Result<void>() : inner(scopes.back());
    if (!shown(value)) return {};
    if (!value->is_array()) return inner(value->is_object() ? value : scopes.back());
    for (const Json& element : *value)
      if (auto r = inner(&element); !r) return r;
    return {};
  }

  Result<void> run(size_t at) {
    while (at < text.size()) {
      size_t open = text.find("{{", at);
      if (open == std::string::npos) break;
      out.append(text.substr(at, open - at));
      bool raw = text.substr(open).starts_with("{{{");
      size_t end = text.find(raw ? "}}}" : "}}", open);
      if (end == std::string::npos)
        return makeError("{}:{}: a tag is not closed (expected }}}})", name, lineAt(open));
      std::string tag(text.substr(open + (raw ? 3 : 2), end - open - (raw ? 3 : 2)));
      at = end + (raw ? 3 : 2);
      if (!raw && (tag.starts_with('#') || tag.starts_with('^'))) {
        std::string key = tag.substr(1);
        size_t close = closing(at, key);
        if (close == std::string::npos)
          return makeError("{}:{}: section '{}' is not closed by {{{{/{}}}}}", name, lineAt(open),
                           key, key);
        if (auto r = section(at, close, lookup(key), tag[0] == '^'); !r) return r;
        at = close + key.size() + 5;
        continue;
      }
      if (!raw && tag.starts_with('/'))
        return makeError("{}:{}: {{{{{}}}}} closes no open section", name, lineAt(open), tag);
      const Json* value = lookup(tag);
      if (value) out += raw ? toText(*value) : htmlEscaped(toText(*value));
    }
    if (at < text.size()) out.append(text.substr(at));
    return {};
  }
};

}  // namespace

std::string htmlEscaped(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

Result<std::string> renderTemplate(std::string_view text, const Json& values,
                                   const std::string& name) {
  Renderer r{text, name, {&values}, {}};
  if (auto done = r.run(0); !done) return done.error();
  return std::move(r.out);
}

}  // namespace shadelab
