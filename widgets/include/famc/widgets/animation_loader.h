// famc/widgets/animation_loader.h: how the inspector reads animations (injectable for tests).
#pragma once

#include <filesystem>
#include <functional>

#include "famc/animation.h"
#include "famc/progress.h"
#include "famc/status.h"

namespace famc::widgets {

// Reads the animation at `path`, reporting progress and honouring cancellation through
// `progress`. Called on a worker thread, so it must be thread-safe.
using AnimationLoader = std::function<StatusOr<Animation>(const std::filesystem::path& path,
                                                          const ProgressContext& progress)>;

// The loader the application uses: famc::ReadAnimation with default options plus `progress`.
AnimationLoader ReadAnimationLoader();

}  // namespace famc::widgets
