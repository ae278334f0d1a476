#pragma once
// The template study: the smallest complete study, to copy when starting a new one.
#include <memory>

#include "tabletop/harness/study.hpp"

namespace tabletop::studies::example {

std::unique_ptr<harness::Study> make_study();

}  // namespace tabletop::studies::example
