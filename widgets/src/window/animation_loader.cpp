#include "famc/widgets/animation_loader.h"

#include <QObject>

#include "famc/io.h"

namespace famc::widgets {

AnimationLoader ReadAnimationLoader(const ReadOptions& options) {
  return [options](const std::filesystem::path& path, const ProgressContext& progress) {
    ReadOptions with_progress = options;
    with_progress.progress = progress;
    return ReadAnimation(path, with_progress);
  };
}

QString AnimationFileFilter() {
  return QObject::tr(
      "Animations (*.obj *.off *.ply *.wrl *.pc2 *.mdd *.gltf *.glb);;glTF 2.0 (*.gltf *.glb);;"
      "All files (*)");
}

}  // namespace famc::widgets
