// 16-bit greyscale PNGs written a row at a time through libpng (the desktop's heightmap export):
// the rows are compressed as they come, so only one is ever in memory.
#pragma once

#include <memory>
#include <string>

#include "platform/platform.h"  // ImageRowWriter

namespace sky {

// Creates `path` and writes the PNG's header; null, with `error` set (the path and why), when it
// cannot. Samples are written big-endian, as PNG stores them, on any machine.
std::unique_ptr<ImageRowWriter> createGreyPng16File(const std::string& path, int width, int height, std::string& error);

}  // namespace sky
