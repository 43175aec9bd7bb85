// The styles of the synthetic dataset: each one is a kind of music (groove, swing, timbre,
// tempo range, meter) and a way of dancing to it (its own key-pose vocabulary and grammar).
// The style label travels with every song (index.json, beats/<id>.json) so a model's output
// can be checked against the style of the music it was given.
#pragma once

#include <array>
#include <string>

namespace dancenet::synth {

enum class Style { House, HipHop, PopRock, Waltz, Latin, Ballad };
inline constexpr int kStyleCount = 6;
inline constexpr std::array<Style, kStyleCount> kAllStyles = {
    Style::House, Style::HipHop, Style::PopRock, Style::Waltz, Style::Latin, Style::Ballad};

// Lower-case name used in files: "house", "hiphop", "poprock", "waltz", "latin", "ballad".
const char* style_name(Style style);
// The style with that name; throws std::runtime_error naming the text when unknown.
Style parse_style(const std::string& name);

}  // namespace dancenet::synth
