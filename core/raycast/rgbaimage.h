// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

namespace palpate {

// An 8-bit RGBA image, rows from the top, as core may not use QImage (no QtGui below render/).
struct RgbaImage
{
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; // width * height * 4

    RgbaImage() = default;
    RgbaImage(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 4, 0) { }
    std::uint8_t *pixel(int x, int y)
    {
        return pixels.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
    }
    const std::uint8_t *pixel(int x, int y) const
    {
        return pixels.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
    }
};

} // namespace palpate
