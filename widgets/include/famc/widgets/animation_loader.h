// famc/widgets/animation_loader.h: how the inspector reads animations (injectable for tests).
#pragma once

#include <QString>
#include <filesystem>
#include <functional>

#include "famc/animation.h"
#include "famc/io.h"
#include "famc/progress.h"
#include "famc/status.h"

namespace famc::widgets {

// Reads the animation at `path`, reporting progress and honouring cancellation through
// `progress`. Called on a worker thread, so it must be thread-safe.
using AnimationLoader = std::function<StatusOr<Animation>(const std::filesystem::path& path,
                                                          const ProgressContext& progress)>;

// The loader the application uses: famc::ReadAnimation with `options` (e.g. the glTF frame rate
// and animation from the command line) plus `progress`.
AnimationLoader ReadAnimationLoader(const ReadOptions& options = {});

// The Open dialog's name filter: every file format ReadAnimation reads, then all files.
QString AnimationFileFilter();

}  // namespace famc::widgets
