// The inspector's `--benchmark-interaction INPUT [--json]`: drives the real window as a user
// would and prints how long each step took until its result was on screen.
//
// Steps: open INPUT and wait for the first decoded view (first_view_s, from the open() call);
// then, through the Encode dock's own controls, a qr change, a qt change and a cluster-count
// change, each `repeats` times alternating between two values (qr_change_s, qt_change_s,
// clusters_change_s: the median, from the control's change until the decoded view has rendered
// the new outcome's animation); then a qr change 300 ms into a cluster-count change (cancel_ms:
// until the older job has stopped and the newer started); then 2 s of playback (playback_fps:
// decoded-view renders per second). max_stall_ms is the longest GUI event-loop stall
// (famc::widgets::StallMeter) from the first decoded view to the end; load_stall_ms the one before;
// stall_ms_by_step the longest stall (wall and GUI-thread CPU) of each step, to tell which one
// holds max_stall_ms.
// Figures are printed to stdout, as text or as one JSON object. GUI thread only.
#pragma once

#include <QString>

namespace famc::widgets {
class InspectorWindow;
}

namespace famc::inspector {

struct InteractionBenchmarkOptions {
  bool json = false;
  int repeats = 3;         // changes per control (>= 1)
  double timeout_s = 600;  // per step; a step that takes longer fails the run
  double playback_s = 2;
};

// Runs the benchmark on the shown `window` (nothing loaded yet) in nested event loops; call it
// from the event loop (e.g. QTimer::singleShot(0, ...)). Returns the exit status: 0, or 1 when
// loading, an encode or a step's wait failed (the reason on stderr).
int RunInteractionBenchmark(famc::widgets::InspectorWindow& window, const QString& path,
                            const InteractionBenchmarkOptions& options);

}  // namespace famc::inspector
