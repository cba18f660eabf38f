// The interactive player window. Keys: Space play/pause, Left/Right step, L loop on/off,
// +/- speed x2 / x0.5, C cycle colouring, S screenshot (famc-play-NNNN.png in the working
// directory), Esc/Q quit; left drag orbits, the wheel zooms. The window title is the HUD:
// frame, frames per second, decode time, speed, colouring, play state.
#pragma once

#include <string>

#include "famc/status.h"
#include "stream_loading.h"

namespace famc::player {

Status RunInteractive(const LoadedStream& stream, const std::string& file_name);

}  // namespace famc::player
