// The options of the commands that draw, trace, time and compare scenes (app/cli.h).
#include "app/cli.h"

namespace shadelab::cli {

// --set name=value, repeatable; one value each, so `render --set k=v diffuse` leaves the scene
// name alone.
void addSetOption(CLI::App* c, std::vector<std::string>& sets, const std::string& description) {
  c->add_option("--set", sets, description)
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

CLI::App* addRender(CLI::App& app, RenderOptions& render) {
  CLI::App* cmd =
      app.add_subcommand("render", "render a scene (or --all) to image files, headless");
  cmd->add_option("scene", render.scene, "scene name (see `shadelab list`)");
  cmd->add_flag("--all", render.all,
                "render every scene into the folder -o, plus contact-sheet.png");
  cmd->add_option("-o,--output", render.output,
                  "output .png/.ppm/.pgm file (a folder with --all); default <scene>.png");
  cmd->add_option("--size", render.size, "image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--time", render.time, "animation time in seconds")->capture_default_str();
  cmd->add_option("--frames", render.frames,
                  "draw this many frames in order (screen passes' feedback accumulates); -o "
                  "out_%04d.png writes each")
      ->capture_default_str();
  cmd->add_option("--fps", render.fps, "frames per second for --frames")->capture_default_str();
  cmd->add_option("--msaa", render.msaa, kMsaaHelp)->default_str(kMsaaDefault);
  addSetOption(cmd, render.sets, "set a parameter: --set name=value (repeatable)");
  cmd->add_option("--shader-dir", render.shaderDir,
                  "shader folder (default: found next to the binary)");
  cmd->add_flag("--gl-debug", render.glDebug, "debug context: print every OpenGL error");
  cmd->add_flag("--timings", render.timings, "print where the wall time goes, phase by phase");
  cmd->add_option("--watch", render.watch,
                  "FILE:LINE:EXPR: write the GLSL expression's value after that line of that "
                  "shader, computed by the driver, as a false-color map (its range printed; NaN "
                  "magenta, Inf orange) in place of the picture");
  cmd->add_flag("--nan-map", render.nanMap,
                "write the pixels whose color is NaN (magenta), infinite (orange) or negative "
                "(cyan) over the dimmed picture, and count them");
  cmd->add_flag("--strict", render.strict,
                "a custom shader's uniform or attribute that nothing feeds is an error (exit 2)");
  return cmd;
}

CLI::App* addView(CLI::App& app, ViewOptions& view, float& viewTime, CLI::Option** timeOption) {
  CLI::App* viewCmd = app.add_subcommand(
      "view",
      "open a scene in a window: orbit/fly camera, every parameter as a widget, live "
      "shader editing (needs a display)");
  viewCmd->add_option("scene", view.scene, "scene name (see `shadelab list`)")
      ->capture_default_str();
  viewCmd->add_option("--size", view.size, "window size WIDTHxHEIGHT")->capture_default_str();
  viewCmd->add_option("--msaa", view.msaa, kMsaaHelp)->default_str(kMsaaDefault);
  addSetOption(viewCmd, view.sets, "set a parameter: --set name=value (repeatable)");
  *timeOption = viewCmd->add_option("--time", viewTime, "fix the animation time, in seconds");
  viewCmd->add_option("--frames", view.frames,
                      "scripted: draw this many frames, then exit (0: until closed)");
  viewCmd->add_option("--watch", view.watch,
                      "FILE:LINE:EXPR: a GLSL expression's value (after that line of that shader, "
                      "computed by the driver) at each pixel probed with P");
  viewCmd->add_option("--screenshot", view.screenshot,
                      "scripted: write the last frame (without the panel) to this .png/.ppm");
  viewCmd->add_option("--record", view.record,
                      "record every frame shown (the picture, without the panel) to this "
                      ".mp4/.webm/.gif, at 60 frames a second (V starts and stops one by hand)");
  viewCmd->add_flag("--with-panel", view.withPanel,
                    "scripted: the screenshot shows the whole window, panel included");
  viewCmd->add_option("--shader-dir", view.shaderDir,
                      "shader folder (default: found next to the binary)");
  viewCmd->add_flag("--gl-debug", view.glDebug, "debug context: print every OpenGL error");
  viewCmd->add_flag("--reference", view.reference,
                    "open showing the live reference: the tracer refining the view (R: raster, "
                    "reference, FLIP map)");

  return viewCmd;
}

// trace, compare <scene> and probe share these.
void addTraceFlags(CLI::App* c, TracedSceneOptions& traced) {
  c->add_option("--size", traced.size, "image size WIDTHxHEIGHT")->capture_default_str();
  c->add_option("--time", traced.time, "animation time in seconds")->capture_default_str();
  c->add_option("--spp", traced.spp, "samples per pixel")->capture_default_str();
  c->add_option("--threads", traced.threads, "threads (0: every core)");
  addSetOption(c, traced.sets, "set a parameter: --set name=value (repeatable)");
  c->add_flag("--quiet", traced.quiet, "no progress bar");
  c->add_flag("--gpu-brdfs", traced.gpuBrdfs,
              "shade the built-in brdfs (phong, blinn-phong, normalmap) with their GLSL on the "
              "tracer's hits, as a custom shader's are, instead of their C++ equations (their "
              "textures at level 0, as the C++ samples them)");
}

CLI::App* addTrace(CLI::App& app, TraceOptions& traceOptions) {
  CLI::App* traceCmd = app.add_subcommand(
      "trace",
      "render a scene with the CPU reference ray tracer (true reflections, refraction, "
      "optional shadows)");
  traceCmd->add_option("scene", traceOptions.traced.scene, "scene name")->required();
  traceCmd->add_option("-o,--output", traceOptions.output,
                       "output image (default <scene>-trace.png)");
  addTraceFlags(traceCmd, traceOptions.traced);

  return traceCmd;
}

CLI::App* addBench(CLI::App& app, BenchOptions& benchOptions) {
  CLI::App* benchCmd = app.add_subcommand(
      "bench",
      "frame times (median, spread), first frame, CPU time, draws, triangles, samples, "
      "memory, per scene");
  benchCmd->add_option("scenes", benchOptions.scenes, "scenes (default: all)");
  benchCmd->add_option("--size", benchOptions.size, "WIDTHxHEIGHT")->capture_default_str();
  benchCmd->add_option("--frames", benchOptions.frames, "frames timed per scene")
      ->capture_default_str();
  benchCmd->add_option("--msaa", benchOptions.msaa, kMsaaHelp)->default_str(kMsaaDefault);
  benchCmd->add_option("--time", benchOptions.time, "animation time of the first frame")
      ->capture_default_str();
  addSetOption(benchCmd, benchOptions.sets, "set a parameter where a scene has it");
  benchCmd->add_option("--shader-dir", benchOptions.shaderDir, "shader folder");
  benchCmd->add_flag("--json", benchOptions.json, "machine-readable output");
  benchCmd->add_flag(
      "--vs-raw", benchOptions.vsRaw,
      "also time raw GL (bench/raw_reference.cpp) on the scenes it covers "
      "(diffuse, scenegraph, phong, normalmap): the framework's overhead as a ratio");
  benchCmd->add_flag(
      "--vs-floor", benchOptions.vsFloor,
      "also time the floor program (bench/lower_bound.cpp: the cheapest plain GL program we could "
      "write for the same picture) on the scenes it covers: what the pipeline costs as a ratio");
  benchCmd->add_flag("--fur-sweep", benchOptions.furSweep,
                     "fur, culled and plain, at 8-60 shells and 0.5-1.5 times --size");
  benchCmd->add_flag("--passes", benchOptions.passes,
                     "also the time of each pass (shadows, clear, mirrors, opaque, sky, fur, "
                     "debug, resolve, post), each ended by glFinish, in frames of their own");

  return benchCmd;
}

CLI::App* addBenchTrace(CLI::App& bench, BenchTraceOptions& o) {
  CLI::App* c = bench.add_subcommand(
      "trace",
      "the reference tracer per scene: rays per second, camera, shadow and bounce rays apart "
      "(median of --runs traces, Embree's build timed apart)");
  c->add_option("scenes", o.scenes, "scenes (default: all)");
  c->add_option("--size", o.size, "WIDTHxHEIGHT")->capture_default_str();
  c->add_option("--spp", o.spp, "samples per pixel")->capture_default_str();
  c->add_option("--runs", o.runs, "traces per scene")->capture_default_str();
  c->add_option("--threads", o.threads, "threads (0: every core)");
  c->add_option("--time", o.time, "animation time")->capture_default_str();
  c->add_flag("--shadows", o.shadows, "shadow rays on in every scene");
  c->add_flag("--bvh", o.bvh, "the lab's own BVH (the web build's) in place of Embree");
  c->add_flag("--custom", o.custom,
              "each scene again with its brdfs' GLSL run by the GPU driver on the tracer's hits "
              "(the path of a custom shader on the surface entry point), beside the C++ path");
  c->add_flag("--live", o.live,
              "the live reference (the viewer's, without a window) on the same view: its rays/s "
              "over its passes beside the trace's");
  c->add_option("--live-seconds", o.liveSeconds, "how long the live reference refines")
      ->capture_default_str()
      ->check(CLI::Range(0.1f, 60.0f));
  c->add_option("--shader-dir", o.shaderDir,
                "the shaders (default: the installed or the source "
                "tree's)");
  addSetOption(c, o.sets, "set a parameter where a scene has it");
  c->add_flag("--json", o.json, "machine-readable output");
  return c;
}

CLI::App* addGolf(CLI::App& app, std::string& output, int& size) {
  CLI::App* golf = app.add_subcommand(
      "golf", "the title slide's 229-byte 2D ray tracer: its exact output (ASCII PGM)");
  golf->add_option("-o,--output", output, "output .pgm (default: standard output)");
  golf->add_option("--size", size, "pixels a side (the slide: 80)")->capture_default_str();
  return golf;
}

CLI::App* addCompare(CLI::App& app, CompareOptions& o) {
  CLI::App* compare =
      app.add_subcommand("compare",
                         "compare A.png B.png (or A.json B.json, rendered alike): FLIP (mean, "
                         "max), PSNR, SSIM and a FLIP heat map; compare <scene>: raster | trace | "
                         "FLIP side by side");
  compare->add_option("inputs", o.inputs, "two images, two scene files, or one scene")
      ->expected(1, 2)
      ->required();
  compare->add_option("-o,--output", o.output,
                      "heat map (two images) or side-by-side sheet (a scene)");
  compare->add_option("--shader-dir", o.traced.shaderDir, "the rasterizer's shader folder");
  compare->add_flag("--json", o.json, "the numbers as one JSON object");
  compare->add_option("--fail-above", o.failAbove,
                      "exit 1 when FLIP's mean is above this (for grading scripts)");
  compare->add_flag("--trace", o.againstTrace,
                    "with one scene (name or file): the rasterizer against the tracer (the "
                    "default for one scene)");
  addTraceFlags(compare, o.traced);

  return compare;
}

}  // namespace shadelab::cli
