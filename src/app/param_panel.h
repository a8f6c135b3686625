// Dear ImGui widgets made from Params: one widget per Param, chosen by its type and range, so no
// scene needs GUI code of its own.
#pragma once

#include "base/params.h"

namespace shadelab {

struct ParamPanelResult {
  bool changed = false;   // some value changed this frame
  bool finished = false;  // an edit ended (slider released, text entered): a good time to rebuild
};

// Draws the widgets, grouped by the name's first part ("camera", "light0", "fur", ...), and
// writes what the user changes back through Params::setValue (so ranges hold).
ParamPanelResult drawParamPanel(Params& params);

}  // namespace shadelab
