#pragma once

// Natural ordering of file names ("img2" before "img10") and the frame number in a name, so
// that left/right image sets pair by number rather than by position.

#include <optional>
#include <string>
#include <vector>

namespace stereotrack {

// True if `a` sorts before `b` when runs of digits compare by value ("a9" < "a10").
bool NaturalLess(const std::string& a, const std::string& b);

// Sorts in place with NaturalLess.
void NaturalSort(std::vector<std::string>* names);

// The last run of digits in the file name of `path` without its extension ("left07.jpg" -> 7,
// "/x/cam2/000123.png" -> 123), or nullopt if the name has no digits.
std::optional<long long> NumberInFileName(const std::string& path);

}  // namespace stereotrack
