// Scene graph nodes: a local transform, an optional mesh + material, and children.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace shadelab {

struct Node {
  std::string name;
  glm::mat4 local{1.0f};
  int mesh = -1;      // index into Scene::meshes, -1 for a pure transform node
  int material = -1;  // index into Scene::materials
  std::vector<Node> children;

  Node& add(Node child) { return children.emplace_back(std::move(child)); }
  bool operator==(const Node&) const = default;
};

// Visits every node depth first, parents before children, with world = parentWorld * local.
using NodeVisitor = std::function<void(const Node& node, const glm::mat4& world)>;
void traverse(const Node& root, const NodeVisitor& visit,
              const glm::mat4& parentWorld = glm::mat4(1.0f));

// First node with this name, depth first; nullptr when there is none.
Node* findNode(Node& root, std::string_view name);
const Node* findNode(const Node& root, std::string_view name);
// Sets `world` to the named node's world transform; false when there is no such node.
bool worldTransform(const Node& root, std::string_view name, glm::mat4& world);

// The lecture's "Operations" slide: a rotation whose z axis points from `from` to `to`.
// The slide takes z = normalize(to - from), x = normalize(z x up), y = x x z; as a model
// rotation that frame is a mirror (determinant -1), so here x = normalize(up x z), y = z x x:
// the same axes with x negated, a proper rotation. (Camera::view uses the slide's frame as
// written: a GL camera looks down -z, which makes it right-handed there.) `to` must differ
// from `from` and not lie straight along `up` from it.
glm::mat3 rotateTowards(glm::vec3 from, glm::vec3 to, glm::vec3 up = {0.0f, 1.0f, 0.0f});

}  // namespace shadelab
