#pragma once
/// \file legend.hpp
/// What is written beside and over the particles: the legend band (phase swatches or a colour
/// bar), its text size, and the montage of several images with one legend.
#include "renderer.hpp"
#include <string>
#include <vector>

namespace render {

/// The legend's text size for an image `height` pixels high (the time stamp's is 4/3 of it).
int label_pixels(int height);

/// The legend in the band [left, left + legend_width) of `img`: a swatch and a name for each of
/// `phases`, or the colour bar of the style's field with its title and five values.
void draw_legend(Image& img, int left, const Style& style, const std::vector<int>& phases);

/// The phases (isph::Phase numbers, ascending) any of `frames` shows in `style`: those with
/// particles, walls only when drawn. What the legend lists (a montage's: of all its panels).
std::vector<int> phases_shown(const std::vector<const isph::FrameData*>& frames,
                              const Style& style);

/// The legend band alone, legend_width x `height`: the swatches of `phases` or the style's
/// colour bar; what a montage puts beside its images (drawn with style.legend = false).
Image legend_image(const Style& style, const std::vector<int>& phases, int height);

/// The images one above the other, each labelled at its bottom left, on the widest one's width;
/// with a `legend`, it stands at the right of them, at the top.
Image stack_images(const std::vector<Image>& images, const std::vector<std::string>& labels,
                   const Image* legend = nullptr);

} // namespace render
