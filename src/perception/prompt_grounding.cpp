#include "flyaware/perception/prompt_grounding.h"

#include "flyaware/perception/box_fit.h"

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

std::optional<CategoryExpectation> categoryOf(const std::string& word) {
  // Typical largest dimension of everyday objects of each noun [m]: household items measured
  // against retail product dimensions (a drinking cup 7-12 cm tall, a whiteboard marker 12-14 cm,
  // a 2 l food container 20-30 cm); wide enough to hold the sizes people use the noun for.
  struct Entry {
    const char* noun;
    std::optional<ShapeClass> shape;
    double lo, hi;            // largest dimension [m]
    double elo = 0, ehi = 0;  // elongation: largest over middle dimension
    int handle = 0;           // +1 has a handle, -1 has none, 0 either
    int open = 0;             // -1 closed (an open top speaks against it), 0 either
  };
  using S = ShapeClass;
  static const Entry table[] = {{"can", S::kCylinder, 0.06, 0.20, 1.0, 2.6, -1, -1},
                                {"tin", S::kCylinder, 0.05, 0.22, 1.0, 2.6, -1, -1},
                                {"bottle", S::kCylinder, 0.12, 0.40, 2.4, 6.0, -1, -1},
                                {"flask", S::kCylinder, 0.12, 0.35, 2.2, 5.0},
                                {"canister", S::kCylinder, 0.10, 0.35, 1.0, 3.0, -1, -1},
                                {"jar", S::kCylinder, 0.06, 0.25, 1.0, 2.5},
                                {"cup", S::kCylinder, 0.05, 0.14, 1.0, 1.8},
                                {"mug", S::kCylinder, 0.07, 0.15, 1.0, 1.8, +1},
                                {"glass", S::kCylinder, 0.06, 0.18, 1.0, 2.5, -1},
                                {"bowl", S::kCylinder, 0.08, 0.35, 1.0, 1.5},
                                {"plate", S::kCylinder, 0.12, 0.35, 1.0, 1.4},
                                {"marker", S::kCylinder, 0.09, 0.16, 4.0, 15},
                                {"pen", S::kCylinder, 0.09, 0.17, 6.0, 20},
                                {"cylinder", S::kCylinder, 0.02, 0.6},
                                {"disc", S::kCylinder, 0.03, 0.4},
                                {"disk", S::kCylinder, 0.03, 0.4},
                                {"box", S::kBox, 0.04, 0.6, 0, 0, 0, -1},
                                {"carton", S::kBox, 0.07, 0.35, 0, 0, 0, -1},
                                {"package", S::kBox, 0.05, 0.5},
                                {"packet", S::kBox, 0.05, 0.35},
                                {"brick", S::kBox, 0.03, 0.25},
                                {"block", S::kBox, 0.02, 0.25},
                                {"cube", S::kBox, 0.02, 0.4, 1.0, 1.3},
                                {"book", S::kBox, 0.12, 0.35},
                                {"case", S::kBox, 0.08, 0.5},
                                {"eraser", S::kBox, 0.04, 0.16},
                                {"ball", S::kSphere, 0.03, 0.3, 1.0, 1.3},
                                {"sphere", S::kSphere, 0.02, 0.5, 1.0, 1.3},
                                {"globe", S::kSphere, 0.1, 0.5, 1.0, 1.3},
                                {"orange", S::kSphere, 0.06, 0.11, 1.0, 1.3},
                                {"apple", S::kSphere, 0.06, 0.11, 1.0, 1.3},
                                {"container", std::nullopt, 0.08, 0.5},
                                {"tub", std::nullopt, 0.08, 0.35},
                                {"bag", std::nullopt, 0.10, 0.5},
                                {"pouch", std::nullopt, 0.08, 0.35},
                                {"tool", std::nullopt, 0.10, 0.45},
                                {"toy", std::nullopt, 0.03, 0.4},
                                {"object", std::nullopt, 0.0, 0.0},
                                {"thing", std::nullopt, 0.0, 0.0},
                                {"one", std::nullopt, 0.0, 0.0}};
  const std::string w = singularWord(word);
  for (const Entry& e : table)
    if (w == e.noun || word == e.noun)
      return CategoryExpectation{e.noun, e.shape, e.lo, e.hi, e.elo, e.ehi, e.handle, e.open};
  return std::nullopt;
}

namespace {

bool isPartNoun(const std::string& w) {
  static const std::set<std::string> parts = {"lid",  "lids",  "cap",     "caps",  "top",
                                              "tops", "cover", "stopper", "label", "handle"};
  return parts.count(w) > 0;
}

}  // namespace

PromptQuery parsePrompt(const std::string& prompt) {
  PromptQuery q;
  q.words = lowerWords(prompt);
  const std::vector<std::string>& w = q.words;
  const std::size_t n = w.size();
  // Relations to another object: "next to the mug", "beside the can", "left of the box",
  // "in front of the cup", "behind the bottle". The words after it name the reference object.
  std::size_t subject_end = n;
  for (std::size_t k = 0; k < n; ++k) {
    std::string rel;
    std::size_t ref = 0;
    if ((w[k] == "next" && k + 1 < n && w[k + 1] == "to") || w[k] == "beside" ||
        w[k] == "besides") {
      rel = "next_to";
      ref = k + (w[k] == "next" ? 2 : 1);
    } else if (w[k] == "near" && k + 1 < n && w[k + 1] != "side") {
      rel = "next_to";
      ref = k + 1;
    } else if ((w[k] == "left" || w[k] == "right") && k + 1 < n && w[k + 1] == "of") {
      rel = w[k] + "_of";
      ref = k + 2;
    } else if (w[k] == "front" && k + 1 < n && w[k + 1] == "of") {
      rel = "in_front_of";
      ref = k + 2;
    } else if (w[k] == "behind" && k + 1 < n) {
      rel = "behind_of";
      ref = k + 1;
    }
    if (!rel.empty() && ref < n) {
      q.relation = rel;
      q.reference.assign(w.begin() + static_cast<long>(ref), w.end());
      subject_end = k;
      break;
    }
  }
  // The object's own noun: the first category word before a "with"/"of" phrase or a relation.
  std::size_t noun_end = subject_end;
  for (std::size_t k = 0; k < subject_end; ++k)
    if (w[k] == "with" || w[k] == "of") {
      noun_end = k;
      break;
    }
  for (std::size_t k = 0; k < noun_end && !q.category; ++k) {
    if (w[k] == "orange" && k + 1 < noun_end)
      continue;  // "orange mug": a colour, not the fruit
    if (auto c = categoryOf(w[k]); c && c->max_extent_m > 0.0)
      q.category = c;
  }
  // "a can of coffee", "a box of cereal": the noun before "of" may come after the contents.
  for (std::size_t k = 0; k < subject_end && !q.category; ++k)
    if (auto c = categoryOf(w[k]); c && c->max_extent_m > 0.0)
      q.category = c;
  for (std::size_t k = 0; k < subject_end; ++k) {
    const std::string s = singularWord(w[k]);
    if (auto it = colorWords().find(w[k]); it != colorWords().end()) {
      // "dark" alone is black; "dark red" is red. "orange" before no noun is the fruit's name.
      if (w[k] == "dark" && k + 1 < n && colorWords().count(w[k + 1]))
        continue;
      if (w[k] == "orange" && q.category && q.category->noun == "orange" &&
          (k + 1 >= subject_end || !categoryOf(w[k + 1])))
        continue;
      // A colour followed (within two words) by a part noun is the part's colour.
      bool part = false;
      for (std::size_t j = k + 1; j < std::min(subject_end, k + 4); ++j) {
        if (isPartNoun(w[j])) {
          part = true;
          break;
        }
        if (!colorWords().count(w[j]) && w[j] != "and" && w[j] != "or")
          break;
      }
      std::vector<std::string>& dst = part ? q.part_colors : q.colors;
      if (std::find(dst.begin(), dst.end(), it->second) == dst.end())
        dst.push_back(it->second);
    }
    if (auto it = shapeWords().find(s); it != shapeWords().end() && !q.shape)
      q.shape = it->second;
    const std::string& x = w[k];
    if (x == "small" || x == "smallest" || x == "little" || x == "tiny" || x == "smaller")
      q.size_word = "small";
    else if (x == "large" || x == "largest" || x == "big" || x == "biggest" || x == "bigger" ||
             x == "larger")
      q.size_word = "large";
    else if (x == "tallest" || x == "tall" || x == "taller")
      q.size_word = "tallest";
    else if (x == "left" || x == "leftmost")
      q.spatial_word = "left";
    else if (x == "right" || x == "rightmost")
      q.spatial_word = "right";
    else if (x == "nearest" || x == "closest" || x == "front" || x == "foremost")
      q.spatial_word = "nearest";
    else if (x == "back" || x == "farthest" || x == "furthest" || x == "far" || x == "rear")
      q.spatial_word = "behind";
  }
  if (!q.shape && q.category && q.category->shape)
    q.shape = q.category->shape;
  // "the box behind" (no object after it): the farthest.
  if (q.relation.empty() && !w.empty() && w.back() == "behind")
    q.spatial_word = "behind";
  return q;
}

std::string candidateLabel(const GroundingCandidate& c) {
  return c.color_name + " " + shapeName(c.shape);
}

namespace {

// How well the colours asked for are seen in `shares`: an asked colour on a quarter of the
// object counts in full, a near colour (red for orange) at most 0.3 [0.02, 1].
double colorMatch(const std::vector<std::string>& asked, const ColorShares& shares) {
  double m = 1.0;
  for (const std::string& col : asked) {
    double exact = 0.0, near = 0.0;
    for (const auto& [name, f] : shares) {
      if (name == col)
        exact += f;
      else if (colorAffinity(col, name) >= 0.3)
        near += f;
    }
    m *= std::max({0.02, std::min(1.0, exact / 0.25), 0.3 * std::min(1.0, near / 0.25)});
  }
  return m;
}

// Whether an asked colour is missing from `shares`: neither it nor a near colour on kPresent of
// the points.
bool colorAbsent(const std::vector<std::string>& asked, const ColorShares& shares) {
  constexpr double kPresent = 0.03;
  for (const std::string& col : asked) {
    double seen = 0.0;
    for (const auto& [name, f] : shares)
      if (name == col || colorAffinity(col, name) >= 0.3)
        seen += f;
    if (seen < kPresent)
      return true;
  }
  return false;
}

// 1 inside the category's size and elongation ranges, falling off log-normally outside them.
double sizeLikelihood(const CategoryExpectation& cat, const Eigen::Vector3d& size_m) {
  if (cat.max_extent_m <= 0.0)
    return 1.0;
  const double x = size_m.maxCoeff();
  if (!(x > 0.0))
    return 0.02;
  double r = 0.0;
  if (x < cat.min_extent_m)
    r = std::log(cat.min_extent_m / x);
  else if (x > cat.max_extent_m)
    r = std::log(x / cat.max_extent_m);
  double l = std::exp(-0.5 * (r / 0.3) * (r / 0.3));
  if (cat.max_elongation > 0.0) {
    Eigen::Vector3d d = size_m;
    std::sort(d.data(), d.data() + 3);
    const double e = d.y() > 0.0 ? d.z() / d.y() : 1.0;
    double re = 0.0;
    if (e < cat.min_elongation)
      re = std::log(cat.min_elongation / e);
    else if (e > cat.max_elongation)
      re = std::log(e / cat.max_elongation);
    l *= std::exp(-0.5 * (re / 0.15) * (re / 0.15));
  }
  return std::max(0.02, l);
}

// Share of a candidate's points off its side that make a handle (BoxFit's ShapeScores::handle:
// a mug's handle in view carries 5-15 % of its points, depth noise on a plain cylinder < 1 %).
constexpr double kHandleShare = 0.02;

// Scores of the candidates against what the query says of the object itself (colours, part
// colours, shape, category size), before relative words.
// `possible` (when given): false for a candidate missing a colour the prompt names.
std::vector<double> attributeScores(const PromptQuery& q, const std::vector<GroundingCandidate>& c,
                                    std::vector<bool>* possible = nullptr) {
  const int n = static_cast<int>(c.size());
  std::vector<double> score(n, 1.0);
  if (possible)
    possible->assign(n, true);
  for (int i = 0; i < n; ++i) {
    const ColorShares own =
        c[i].color_shares.empty() ? ColorShares{{c[i].color_name, 1.0}} : c[i].color_shares;
    const ColorShares& top = c[i].top_color_shares.empty() ? own : c[i].top_color_shares;
    if (possible && (colorAbsent(q.colors, own) || colorAbsent(q.part_colors, own)))
      (*possible)[i] = false;
    if (!q.colors.empty())
      score[i] *= colorMatch(q.colors, own);
    if (!q.part_colors.empty())
      score[i] *= std::max(colorMatch(q.part_colors, top), 0.5 * colorMatch(q.part_colors, own));
    if (q.shape)
      // With a category, its size and elongation speak for the shape too, and a shape class from
      // a partial view is the weaker evidence.
      score[i] *= c[i].shape == *q.shape ? 1.0 : (q.category ? 0.6 : 0.4);
    if (q.category) {
      score[i] *= sizeLikelihood(*q.category, c[i].size_m);
      // A handle seen on the side; an unseen one may be behind the object.
      const bool handle = c[i].handle_share >= kHandleShare;
      if (q.category->handle > 0 && !handle)
        score[i] *= 0.6;
      else if (q.category->handle < 0 && handle)
        score[i] *= 0.4;
      // An open top seen from above speaks against a closed noun. An inside not seen says
      // nothing (a low or far view, a real mug's dark inside): the open nouns score no penalty.
      if (q.category->open < 0 && c[i].open_share >= kOpenTopShare)
        score[i] *= 0.4;
    }
  }
  return score;
}

}  // namespace

Grounding groundPrompt(const PromptQuery& q, const std::vector<GroundingCandidate>& c) {
  Grounding g;
  const int n = static_cast<int>(c.size());
  if (n == 0) {
    g.reason = "no object candidates in view";
    return g;
  }
  std::vector<bool> possible;
  std::vector<double> score = attributeScores(q, c, &possible);
  if (std::none_of(possible.begin(), possible.end(), [](bool b) { return b; })) {
    std::string seen;
    for (int i = 0; i < n; ++i)
      seen += (i ? ", " : "") + candidateLabel(c[i]);
    g.reason = "nothing matches the prompt among " + std::to_string(n) +
               " candidates: no candidate has every colour it names (" + seen + ")";
    return g;
  }
  for (int i = 0; i < n; ++i)
    if (!possible[i])
      score[i] *= 0.01;
  // Relative words compare the candidates that fit the rest of the prompt: "the small red
  // container" is the smaller of the red containers, not of everything on the table.
  const double fit_best = *std::max_element(score.begin(), score.end());
  std::vector<int> peers;
  for (int i = 0; i < n; ++i)
    if (score[i] >= 0.25 * fit_best)
      peers.push_back(i);
  // Rank-based terms among the peers: 1 for the extreme one, falling off to 0.25 at the other
  // end; candidates outside the peers take the lowest term.
  auto rankTerm = [&](const std::vector<double>& key, bool ascending) {
    std::vector<int> order(peers);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return ascending ? key[a] < key[b] : key[a] > key[b]; });
    const int m = static_cast<int>(order.size());
    std::vector<double> term(n, 0.25);
    for (int r = 0; r < m; ++r)
      term[order[r]] = m == 1 ? 1.0 : 1.0 - 0.75 * r / (m - 1.0);
    for (int i = 0; i < n; ++i)
      score[i] *= term[i];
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
  // A relation to another object: ground the reference, then weigh by where each candidate
  // stands from it.
  if (!q.relation.empty()) {
    std::string ref_text;
    for (const std::string& w : q.reference)
      ref_text += w + " ";
    PromptQuery rq = parsePrompt(ref_text);
    const std::vector<double> rs = attributeScores(rq, c);
    int r = -1;
    for (int i = 0; i < n; ++i)
      if (r < 0 || rs[i] > rs[r])
        r = i;
    for (int i = 0; i < n; ++i) {
      if (i == r) {
        score[i] *= 0.1;  // an object is not next to itself
        continue;
      }
      const Eigen::Vector3d d = c[i].center_m - c[r].center_m;
      const double reach = 0.5 * (c[i].size_m.head<2>().norm() + c[r].size_m.head<2>().norm());
      double t = 1.0;
      if (q.relation == "next_to")
        t = std::exp(-std::max(0.0, d.norm() - reach) / 0.15);
      else if (q.relation == "left_of")
        t = d.x() < 0.0 ? 1.0 : 0.2;
      else if (q.relation == "right_of")
        t = d.x() > 0.0 ? 1.0 : 0.2;
      else if (q.relation == "in_front_of")
        t = c[i].center_m.norm() < c[r].center_m.norm() ? 1.0 : 0.2;
      else if (q.relation == "behind_of")
        t = c[i].center_m.norm() > c[r].center_m.norm() ? 1.0 : 0.2;
      if (q.relation != "next_to")
        t *= std::exp(-std::max(0.0, d.norm() - reach) / 0.4);
      score[i] *= std::max(0.05, t);
    }
  }
  // Without any attribute, prefer the nearest candidate mildly.
  if (q.colors.empty() && q.part_colors.empty() && !q.shape && !q.category && q.size_word.empty() &&
      q.spatial_word.empty() && q.relation.empty()) {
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
  if (!(score[b] > 1e-6)) {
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
  // A prompt with no word the grounding understands (a brand, a name) is answered by the
  // nearest-object default alone: half the confidence, so a mask server is asked when there is one.
  if (q.colors.empty() && q.part_colors.empty() && !q.shape && !q.category && q.size_word.empty() &&
      q.spatial_word.empty() && q.relation.empty())
    g.confidence *= 0.5;
  return g;
}

}  // namespace flyaware::perception
