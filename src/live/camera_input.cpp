// A mouse and keys as a camera move (live/camera_input.h).
#include "live/camera_input.h"

namespace shadelab {

CameraMove cameraMove(const CameraInput& in) {
  CameraMove move{.flying = in.flying, .viewHeight = in.viewHeight};
  if (!in.panelHasMouse) {
    if (in.left) move.turn = in.mouseDelta;
    if (in.right) move.pan = in.mouseDelta;
    move.zoom = in.wheel;
  }
  if (!in.panelHasKeyboard && in.flying) move.fly = in.keys * (in.shift ? 2.0f : 0.6f) * in.dt;
  return move;
}

}  // namespace shadelab
