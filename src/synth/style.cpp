// Names of the synthetic dataset's styles.
#include "dancenet/synth/style.hpp"

#include <stdexcept>

namespace dancenet::synth {

const char* style_name(Style style) {
  switch (style) {
    case Style::House: return "house";
    case Style::HipHop: return "hiphop";
    case Style::PopRock: return "poprock";
    case Style::Waltz: return "waltz";
    case Style::Latin: return "latin";
    case Style::Ballad: return "ballad";
  }
  throw std::runtime_error("unknown style value");
}

Style parse_style(const std::string& name) {
  for (Style s : kAllStyles)
    if (name == style_name(s)) return s;
  throw std::runtime_error("unknown style '" + name +
                           "' (expected house, hiphop, poprock, waltz, latin or ballad)");
}

}  // namespace dancenet::synth
