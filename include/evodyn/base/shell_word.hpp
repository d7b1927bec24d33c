#pragma once
// Text as one word of a /bin/sh command line: as it is when it holds only characters the shell
// reads literally, else in single quotes (inside which every byte but ' is literal).
#include <string>

namespace evodyn {

std::string shell_word(const std::string& text);

}  // namespace evodyn
