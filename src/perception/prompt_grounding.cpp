#include "flyaware/perception/prompt_grounding.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace flyaware::perception {

std::string singularWord(const std::string& w) {
  if (w.size() > 4 && w.compare(w.size() - 3, 3, "ies") == 0)
    return w.substr(0, w.size() - 3) + "y";
  if (w.size() > 4 &&
      (w.compare(w.size() - 3, 3, "xes") == 0 || w.compare(w.size() - 4, 4, "shes") == 0))
    return w.substr(0, w.size() - 2);
  if (w.size() > 3 && w.back() == 's' && w[w.size() - 2] != 's')
    return w.substr(0, w.size() - 1);
  return w;
}

std::vector<std::string> lowerWords(const std::string& text) {
  std::string t;
  for (char ch : text)
    t.push_back(std::isalnum(static_cast<unsigned char>(ch))
                    ? static_cast<char>(std::tolower(static_cast<unsigned char>(ch)))
                    : ' ');
  std::istringstream ss(t);
  std::vector<std::string> out;
  for (std::string w; ss >> w;)
    out.push_back(w);
  return out;
}

namespace {

const std::map<std::string, std::string>& colorWords() {
  static const std::map<std::string, std::string> m = {
      {"red", "red"},       {"crimson", "red"},   {"scarlet", "red"},   {"maroon", "red"},
      {"orange", "orange"}, {"yellow", "yellow"}, {"golden", "yellow"}, {"gold", "yellow"},
      {"green", "green"},   {"olive", "green"},   {"cyan", "cyan"},     {"turquoise", "cyan"},
      {"teal", "cyan"},     {"blue", "blue"},     {"navy", "blue"},     {"purple", "purple"},
      {"violet", "purple"}, {"pink", "pink"},     {"magenta", "pink"},  {"brown", "brown"},
      {"tan", "brown"},     {"beige", "brown"},   {"black", "black"},   {"dark", "black"},
      {"white", "white"},   {"silver", "gray"},   {"gray", "gray"},     {"grey", "gray"}};
  return m;
}

const std::map<std::string, ShapeClass>& shapeWords() {
  static const std::map<std::string, ShapeClass> m = {{"box", ShapeClass::kBox},
                                                      {"carton", ShapeClass::kBox},
                                                      {"package", ShapeClass::kBox},
                                                      {"block", ShapeClass::kBox},
                                                      {"cube", ShapeClass::kBox},
                                                      {"brick", ShapeClass::kBox},
                                                      {"book", ShapeClass::kBox},
                                                      {"case", ShapeClass::kBox},
                                                      {"can", ShapeClass::kCylinder},
                                                      {"cylinder", ShapeClass::kCylinder},
                                                      {"cylindrical", ShapeClass::kCylinder},
                                                      {"bottle", ShapeClass::kCylinder},
                                                      {"tin", ShapeClass::kCylinder},
                                                      {"jar", ShapeClass::kCylinder},
                                                      {"mug", ShapeClass::kCylinder},
                                                      {"cup", ShapeClass::kCylinder},
                                                      {"container", ShapeClass::kCylinder},
                                                      {"disc", ShapeClass::kCylinder},
                                                      {"disk", ShapeClass::kCylinder},
                                                      {"ball", ShapeClass::kSphere},
                                                      {"sphere", ShapeClass::kSphere},
                                                      {"spherical", ShapeClass::kSphere},
                                                      {"globe", ShapeClass::kSphere}};
  return m;
}

// Words whose colour meaning is weaker than another sense ("orange" the fruit is also a colour).
double colorAffinity(const std::string& asked, const std::string& seen) {
  if (asked == seen)
    return 1.0;
  static const std::set<std::pair<std::string, std::string>> near = {
      {"red", "pink"},     {"pink", "red"},     {"red", "orange"},    {"orange", "red"},
      {"orange", "brown"}, {"brown", "orange"}, {"orange", "yellow"}, {"yellow", "orange"},
      {"blue", "cyan"},    {"cyan", "blue"},    {"green", "cyan"},    {"cyan", "green"},
      {"gray", "white"},   {"white", "gray"},   {"gray", "black"},    {"black", "gray"},
      {"purple", "blue"},  {"purple", "pink"},  {"brown", "red"},     {"red", "brown"}};
  return near.count({asked, seen}) ? 0.3 : 0.02;
}

}  // namespace

PromptQuery parsePrompt(const std::string& prompt) {
  PromptQuery q;
  q.words = lowerWords(prompt);
  for (std::size_t k = 0; k < q.words.size(); ++k) {
    const std::string w = q.words[k], s = singularWord(w);
    const std::string next = k + 1 < q.words.size() ? q.words[k + 1] : "";
    if (auto it = colorWords().find(w); it != colorWords().end()) {
      // "dark" alone is black; "dark red" is red.
      if (!(w == "dark" && k + 1 < q.words.size() && colorWords().count(next)))
        if (std::find(q.colors.begin(), q.colors.end(), it->second) == q.colors.end())
          q.colors.push_back(it->second);
    }
    if (auto it = shapeWords().find(s); it != shapeWords().end() && !q.shape)
      q.shape = it->second;
    if (w == "small" || w == "smallest" || w == "little" || w == "tiny")
      q.size_word = "small";
    else if (w == "large" || w == "largest" || w == "big" || w == "biggest")
      q.size_word = "large";
    else if (w == "tallest" || w == "tall" || w == "taller")
      q.size_word = "tallest";
    else if (w == "left" || w == "leftmost")
      q.spatial_word = "left";
    else if (w == "right" || w == "rightmost")
      q.spatial_word = "right";
    else if (w == "nearest" || w == "closest" || w == "near" || w == "front")
      q.spatial_word = "nearest";
    else if (w == "behind" || w == "back" || w == "farthest" || w == "furthest" || w == "far")
      q.spatial_word = "behind";
  }
  // "in front of" and "to the right of" name a reference object, but the subject still stands
  // on that side: the nearest / rightmost reading is the useful default.
  return q;
}

std::string candidateLabel(const GroundingCandidate& c) {
  return c.color_name + " " + shapeName(c.shape);
}

Grounding groundPrompt(const PromptQuery& q, const std::vector<GroundingCandidate>& c) {
  Grounding g;
  const int n = static_cast<int>(c.size());
  if (n == 0) {
    g.reason = "no object candidates in view";
    return g;
  }
  std::vector<double> score(n, 1.0);
  // Colour: the best affinity over the asked colours.
  if (!q.colors.empty()) {
    for (int i = 0; i < n; ++i) {
      double a = 0.0;
      for (const std::string& col : q.colors)
        a = std::max(a, colorAffinity(col, c[i].color_name));
      score[i] *= a;
    }
  }
  if (q.shape)
    for (int i = 0; i < n; ++i)
      score[i] *= c[i].shape == *q.shape ? 1.0 : 0.3;
  // Rank-based terms: 1 for the extreme candidate, falling off to 0.25 for the other end.
  auto rankTerm = [&](const std::vector<double>& key, bool ascending) {
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return ascending ? key[a] < key[b] : key[a] > key[b]; });
    for (int r = 0; r < n; ++r)
      score[order[r]] *= n == 1 ? 1.0 : 1.0 - 0.75 * r / (n - 1.0);
  };
  std::vector<double> key(n);
  if (!q.size_word.empty()) {
    for (int i = 0; i < n; ++i)
      key[i] = q.size_word == "tallest" ? c[i].size_m.z() : c[i].size_m.prod();
    rankTerm(key, q.size_word == "small");
  }
  if (!q.spatial_word.empty()) {
    for (int i = 0; i < n; ++i)
      key[i] = (q.spatial_word == "left" || q.spatial_word == "right") ? c[i].center_m.x()
                                                                       : c[i].center_m.norm();
    rankTerm(key, q.spatial_word == "left" || q.spatial_word == "nearest");
  }
  // Without any attribute, prefer the nearest candidate mildly.
  if (q.colors.empty() && !q.shape && q.size_word.empty() && q.spatial_word.empty()) {
    for (int i = 0; i < n; ++i)
      key[i] = c[i].center_m.norm();
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
    for (int r = 0; r < n; ++r)
      score[order[r]] *= 1.0 - 0.1 * r / std::max(1, n - 1);
  }
  // Evidence: among equals, the candidate seen with more points (a whole object, not a blob).
  double most = 1.0;
  for (int i = 0; i < n; ++i)
    most = std::max(most, static_cast<double>(c[i].points));
  for (int i = 0; i < n; ++i)
    score[i] *= 0.8 + 0.2 * c[i].points / most;
  g.ranking.resize(n);
  std::iota(g.ranking.begin(), g.ranking.end(), 0);
  std::stable_sort(g.ranking.begin(), g.ranking.end(),
                   [&](int a, int b) { return score[a] > score[b]; });
  const double total = std::accumulate(score.begin(), score.end(), 0.0);
  const int b = g.ranking.front();
  if (score[b] < 0.05) {
    std::string seen;
    for (int i = 0; i < n; ++i)
      seen += (i ? ", " : "") + candidateLabel(c[i]);
    g.reason =
        "nothing matches the prompt among " + std::to_string(n) + " candidates (" + seen + ")";
    return g;
  }
  g.probability.resize(n);
  for (int i = 0; i < n; ++i)
    g.probability[i] = score[i] / total;
  g.best = b;
  g.confidence = g.probability[b];
  return g;
}

}  // namespace flyaware::perception
