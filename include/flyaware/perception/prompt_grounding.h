// Grounding a text prompt ("the red can of coffee beans", "the small box on the left") to one
// of the segmented candidates by its words: colour, shape, size and spatial words.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "flyaware/core/inertia_model.h"
#include "flyaware/perception/point_cloud.h"

namespace flyaware::perception {

/// What a category noun ("can", "mug", "marker") says of an object's shape and size.
struct CategoryExpectation {
  std::string noun;
  std::optional<ShapeClass> shape;  ///< none: any shape (a bag, a container, a tool)
  double min_extent_m = 0.0;        ///< typical largest dimension, lower end [m]
  double max_extent_m = 0.0;        ///< ... upper end [m]
  /// Typical elongation, largest over middle dimension (a bottle 2.4-6, a cup 1-1.8; 0: any)
  double min_elongation = 0.0, max_elongation = 0.0;
  /// How a handle on its side speaks for the noun: +1 it has one (a mug), -1 it has none (a can,
  /// a bottle), 0 either.
  int handle = 0;
  /// -1: the noun names a closed object (a can, a bottle, a box), against which an open top seen
  /// from above speaks; 0: either (a cup's inside may be out of view).
  int open = 0;
};

/// The category a noun names (singular or plural), if the table knows it.
std::optional<CategoryExpectation> categoryOf(const std::string& word);

/// What a prompt asks for.
struct PromptQuery {
  std::vector<std::string> colors;              ///< colour names of the object itself
  std::vector<std::string> part_colors;         ///< colours of its top part ("with the red lid")
  std::optional<ShapeClass> shape;              ///< from box, can, cylinder, bottle, ball, ...
  std::optional<CategoryExpectation> category;  ///< the object's noun, when known
  std::string size_word;                        ///< "small", "large", "tallest" or ""
  std::string spatial_word;                     ///< "left", "right", "nearest", "behind" or ""
  /// A relation to another object: "next_to", "left_of", "right_of", "in_front_of", "behind_of"
  /// or "" (then `reference` is empty).
  std::string relation;
  std::vector<std::string> reference;  ///< the words naming that other object
  std::vector<std::string> words;      ///< all lower-case words
};

/// Parses the attribute words of a prompt (case-insensitive; plural-tolerant).
PromptQuery parsePrompt(const std::string& prompt);

/// The lower-case alphanumeric words of a text.
std::vector<std::string> lowerWords(const std::string& text);
/// "boxes" -> "box", "candies" -> "candy", "beans" -> "bean".
std::string singularWord(const std::string& word);

/// Share of an object's points per colour name.
using ColorShares = std::vector<std::pair<std::string, double>>;

/// What the grounding knows of one candidate.
struct GroundingCandidate {
  std::string color_name;
  ShapeClass shape = ShapeClass::kBox;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();    ///< l, w, h
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();  ///< camera optical frame
  int points = 1;                                      ///< how many points support it
  ColorShares color_shares;                            ///< all its points (empty: color_name alone)
  ColorShares top_color_shares;  ///< the points of its top part (empty: color_shares)
  double handle_share = 0.0;     ///< share of its points on a handle off its side (BoxFit)
  double open_share = 0.0;       ///< share of its far rim's points below the rim (BoxFit)
};

/// "red cylinder", "brown box", ...
std::string candidateLabel(const GroundingCandidate& c);

/// The grounded candidate.
struct Grounding {
  int best = -1;                    ///< -1: nothing matches
  double confidence = 0.0;          ///< its share of the total match score [0, 1]
  std::string reason;               ///< why nothing matched
  std::vector<int> ranking;         ///< candidates by decreasing score (best first)
  std::vector<double> probability;  ///< per candidate, summing to 1 when any matches
};

/// Scores each candidate against the query; a colour the prompt names and no candidate has means
/// nothing matches.
Grounding groundPrompt(const PromptQuery& query, const std::vector<GroundingCandidate>& candidates);

}  // namespace flyaware::perception
