#pragma once
// Numbers for people and for files: the shortest decimal that reads back as the same float.

#include <string>

namespace signwright {

// "101", "-12", "4.35", "0.1": shortest text that parses back to exactly `value` as a float.
std::string formatFloat(float value);
// The double nearest to that text, so JSON writers print it short ("0.1", not "0.10000000149").
double shortestDouble(float value);

// The one rule for comparing a number read from a document or an option against a limit of the
// schema: the number is compared as the float it is stored as, the limits as the floats they are.
// So a value written as the schema prints its own limit ("4.35") is inside that limit, although
// the double 4.35 lies a little above the float 4.35f. NaN is outside; so is an infinity, unless
// the limit is one.
bool insideLimits(double value, double min, double max);

}  // namespace signwright
