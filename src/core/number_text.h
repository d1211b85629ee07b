#pragma once
// How quatview writes a double for a person and in its JSON: the shortest text that reads back as the
// same value ("0.05", "255", "8.828180325246348e-44"), a whole number below 1e15 in plain digits
// ("1000000000", never "1e+09"); -0 is "-0.0", so that JSON reads it back with its sign.
#include <string>

namespace quatview {

std::string numberText(double value);

}  // namespace quatview
