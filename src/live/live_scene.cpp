// LiveScene: each change built aside and swapped in only when the whole of it worked.
#include "live/live_scene.h"

#include "base/file.h"
#include "builtin/common.h"
#include "scenefile/scene_file.h"

namespace shadelab {

Result<void> LiveScene::resize(glm::ivec2 size) {
  auto r =
      Renderer::create({.shaderDir = shaderDir_, .width = size.x, .height = size.y, .msaa = msaa_});
  if (!r) return r.error();
  if (spec_)
    if (auto u = r->upload(scene_); !u) return u.error();
  dropProbeShader();
  renderer_ = std::move(*r);
  watchFiles();
  return {};
}

Result<void> LiveScene::show(std::shared_ptr<const SceneSpec> spec, Params params, float t) {
  std::vector<std::string> warnings;
  auto built = buildScene(*spec, params, t, warnings);
  if (!built) return built.error();
  if (auto u = renderer_->upload(*built); !u) {
    if (spec_) (void)renderer_->upload(scene_);  // it uploaded before: the scene on screen again
    return makeError("{}: {}", spec->name, u.error().message);
  }
  // Another scene starts its fur's trail afresh; a rebuild or a reload of the same keeps it.
  if (!spec_ || spec->name != spec_->name) furRing_.clear();
  spec_ = std::move(spec);
  params_ = std::move(params);
  scene_ = std::move(*built);
  warnings_ = std::move(warnings);
  ++version_;
  warnings_.insert(warnings_.end(), renderer_->warnings().begin(), renderer_->warnings().end());
  sceneFile_.watch(isSceneFile(spec_->name) ? std::vector<std::string>{spec_->name}
                                            : std::vector<std::string>{});
  watchFiles();
  return {};
}

Result<void> LiveScene::select(std::shared_ptr<const SceneSpec> spec,
                               const std::vector<std::string>& sets, float t) {
  Params params = defaultParams(*spec);
  for (const std::string& s : sets)
    if (auto r = params.assign(s); !r) return r.error();
  return show(std::move(spec), std::move(params), t);
}

Result<void> LiveScene::open(const std::string& nameOrPath, float t) {
  auto spec = openScene(nameOrPath);
  if (!spec) return spec.error();
  return select(*spec, {}, t);
}

Result<void> LiveScene::rebuild(float t) {
  return show(spec_, params_, t);
}

Result<void> LiveScene::set(const std::string& assignment, float t, bool rebuildScene) {
  if (!spec_) return makeError("no scene is loaded");
  Params next = params_;
  if (auto r = next.assign(assignment); !r) return r.error();
  if (!rebuildScene) {
    params_ = std::move(next);
    return {};
  }
  return show(spec_, std::move(next), t);
}

Result<bool> LiveScene::reloadChangedSceneFile(float t) {
  if (!spec_ || !sceneFile_.changed()) return false;
  if (auto r = reloadSceneFile(t); !r) return r.error();
  return true;
}

bool LiveScene::isTheSceneFile(const std::string& path) const {
  return spec_ && isSceneFile(spec_->name) && path == spec_->name;
}

Result<void> LiveScene::reloadSceneFile(float t) {
  if (!spec_ || !isSceneFile(spec_->name)) return makeError("the scene is not a scene file");
  auto loaded = loadSceneFile(spec_->name);
  if (!loaded) return loaded.error();
  auto next = std::make_shared<const SceneSpec>(std::move(*loaded));
  Params kept = defaultParams(*next);
  // A Param the person set keeps its value; one left at its default takes the file's new
  // default (the file's light edited is the light drawn). Out of the new range: the default.
  for (const Param& p : params_.list())
    if (const Param* q = kept.find(p.name); q && q->type == p.type && p.value != p.defaultValue)
      (void)kept.setValue(p.name, p.value);
  return show(std::move(next), std::move(kept), t);
}

Result<bool> LiveScene::reloadChangedShaders() {
  if (!renderer_ || !shaderFiles_.changed()) return false;
  auto r = renderer_->reloadShaders();
  watchFiles();  // an #include may have been added or removed
  if (!r) return r.error();
  ++version_;
  return true;
}

Result<void> LiveScene::editFile(const std::string& path, const std::string& text, float t) {
  if (auto w = writeFileAtomic(path, text); !w) return w.error();
  if (isTheSceneFile(path)) return reloadSceneFile(t);
  if (!renderer_) return makeError("no renderer to reload");
  auto r = renderer_->reloadShaders();
  watchFiles();  // an #include may have been added or removed
  if (!r) return r.error();
  ++version_;
  return {};
}

void LiveScene::pose(float t) {
  poseScene(*spec_, scene_, params_, t);
}

std::vector<std::string> LiveScene::editableFiles() const {
  std::vector<std::string> files = sceneFile_.files();
  if (renderer_)
    for (const std::string& f : renderer_->shaderFiles()) files.push_back(f);
  return files;
}

void LiveScene::watchFiles() {
  if (renderer_) shaderFiles_.watch(renderer_->shaderFiles());
}

}  // namespace shadelab
