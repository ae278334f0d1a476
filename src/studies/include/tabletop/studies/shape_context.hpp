#pragma once
// Study 7 (thesis sec. 7.4): grasping points in images from global shape (shape context + SVM)
// against local appearance (Saxena's filter bank + logistic regression), on synthetic labelled
// images of the thesis's 8 classes.
#include <memory>

#include "tabletop/studies/study.hpp"

namespace tabletop::studies {

std::unique_ptr<Study> make_shape_context_study();

}  // namespace tabletop::studies
