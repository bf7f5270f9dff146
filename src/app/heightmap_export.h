// skyscape --export-heightmap FILE.png: the heights of --export-area, one sample every
// --export-cell metres, as a 16-bit greyscale PNG and FILE.json beside it (the area, the height
// range 0 and 65535 stand for, the world's settings), written with no window and no GL
// (core/terrain/heightmap.h samples, the host writes the PNG). docs/automation.md tells how to
// bring the file into other tools.
#pragma once

#include "core/config/settings.h"
#include "platform/platform.h"

namespace sky {

// Writes both files and says so on stdout; returns the exit code: 0, 1 when a file could not be
// written, 2 for an area that cannot be exported (a usage error), each with one line on stderr.
int exportHeightmap(const Settings& settings, Host& host);

}  // namespace sky
