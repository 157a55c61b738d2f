#pragma once
// The one error type of rubicon_render, shared by the GL context and the encoders.

#include <stdexcept>

namespace rubicon::render {

// Something the renderer or an encoder cannot do (no GL context, no encoder): a sentence for the
// user, not a bug.
struct RenderError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace rubicon::render
