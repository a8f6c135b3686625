// Param widgets.
#include "app/param_panel.h"

#include <imgui.h>

#include <cstring>
#include <map>

#include <glm/gtc/type_ptr.hpp>

namespace shadelab {

namespace {

std::string groupOf(const std::string& name) {
  size_t dot = name.find('.');
  return dot == std::string::npos ? "scene" : name.substr(0, dot);
}

// The widget of p's type, editing v; returns whether it changed v.
bool editValue(const Param& p, ParamValue& v) {
  bool changed = false;
  const char* label = p.name.c_str();
  switch (p.type) {
    case ParamType::Bool:
      changed = ImGui::Checkbox(label, &std::get<bool>(v));
      break;
    case ParamType::Int:
      changed = ImGui::SliderInt(label, &std::get<int>(v), int(p.min), int(p.max));
      break;
    case ParamType::Float: {
      // Wide ranges (0.001 .. 1000) are easier on a logarithmic slider.
      bool log = p.min > 0.0f && p.max / p.min > 100.0f;
      changed = ImGui::SliderFloat(label, &std::get<float>(v), p.min, p.max, "%.3f",
                                   log ? ImGuiSliderFlags_Logarithmic : 0);
      break;
    }
    case ParamType::Vec3: {
      float speed = std::max(0.01f, (p.max - p.min) * 1e-4f);
      changed =
          ImGui::DragFloat3(label, glm::value_ptr(std::get<glm::vec3>(v)), speed, p.min, p.max);
      break;
    }
    case ParamType::Color:
      changed = ImGui::ColorEdit3(label, glm::value_ptr(std::get<glm::vec3>(v)),
                                  p.max > 1.0f ? ImGuiColorEditFlags_HDR | ImGuiColorEditFlags_Float
                                               : ImGuiColorEditFlags_Float);
      break;
    case ParamType::Choice: {
      std::string& current = std::get<std::string>(v);
      if (ImGui::BeginCombo(label, current.c_str())) {
        for (const std::string& c : p.choices)
          if (ImGui::Selectable(c.c_str(), c == current)) {
            current = c;
            changed = true;
          }
        ImGui::EndCombo();
      }
      break;
    }
    case ParamType::Path: {
      char buffer[1024];
      std::strncpy(buffer, std::get<std::string>(v).c_str(), sizeof buffer - 1);
      buffer[sizeof buffer - 1] = 0;
      if (ImGui::InputText(label, buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue)) {
        std::get<std::string>(v) = buffer;
        changed = true;
      }
      break;
    }
  }
  return changed;
}

// One widget; returns whether it changed the value (written back range-checked).
bool drawWidget(Params& params, const Param& p, ParamPanelResult& result) {
  ParamValue v = p.value;
  bool changed = editValue(p, v);
  if (ImGui::IsItemHovered() && !p.description.empty())
    ImGui::SetTooltip("%s", p.description.c_str());
  if (ImGui::IsItemDeactivatedAfterEdit() ||
      (changed &&
       (p.type == ParamType::Bool || p.type == ParamType::Choice || p.type == ParamType::Path)))
    result.finished = true;
  if (changed && params.setValue(p.name, v)) return true;
  return false;
}

}  // namespace

ParamPanelResult drawParamPanel(Params& params) {
  ParamPanelResult result;
  // Groups in the order their first Param was declared.
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::string>> groups;
  for (const Param& p : params.list()) {
    std::string g = groupOf(p.name);
    if (!groups.count(g)) order.push_back(g);
    groups[g].push_back(p.name);
  }
  for (const std::string& g : order) {
    bool open = g == "scene" || g == "camera" || g == "light0";
    if (!ImGui::CollapsingHeader(g.c_str(), open ? ImGuiTreeNodeFlags_DefaultOpen : 0)) continue;
    ImGui::PushID(g.c_str());
    for (const std::string& name : groups[g])
      // Copied: setValue may not invalidate the reference, but a rebuild elsewhere might.
      if (drawWidget(params, Param(*params.find(name)), result)) result.changed = true;
    ImGui::PopID();
  }
  return result;
}

}  // namespace shadelab
