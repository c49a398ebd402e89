// Numbers as a user types them on a command line: a decimal number or a
// fraction such as 1/255 (POV-Ray's bailout is written that way), shared by
// --min-weight and bench's --min-weights so both accept the same text; and
// numbers as messages and command lines print them.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace whitted {

// The value of "0.5", "1e-3" or "1/255"; nullopt for anything else: an
// empty side ("1/", "/2"), a zero denominator ("1/0", "0/0"), text after
// the number, or a value that is not finite ("nan", "inf", "1e999").
std::optional<double> parse_number_or_fraction(std::string_view text);

// `v` as a stream prints it with `digits` significant digits ("0.003922", "1e-05").
std::string significant(double v, int digits);

}  // namespace whitted
