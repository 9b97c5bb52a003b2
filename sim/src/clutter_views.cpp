#include "flyaware/sim/clutter_views.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "offscreen_renderer.h"

namespace flyaware::sim {

namespace {

constexpr int kWidth = 640, kHeight = 480;
constexpr double kFovyDeg = 42.5;      // the D435i colour camera of aerial_manipulator.xml
constexpr double kTableTopZ = 0.75;    // [m]
constexpr double kSigmaAt1m = 0.0025;  // D435 depth noise sigma(z) = s z^2 [m at 1 m]

struct Colour {
  const char* name;
  double r, g, b;
};

// Colours that read as their name under the scene's light.
const std::vector<Colour>& palette() {
  static const std::vector<Colour> p = {{"red", 0.80, 0.08, 0.08},    {"green", 0.10, 0.60, 0.15},
                                        {"blue", 0.10, 0.20, 0.80},   {"yellow", 0.90, 0.80, 0.10},
                                        {"orange", 0.95, 0.45, 0.05}, {"purple", 0.50, 0.15, 0.70},
                                        {"white", 0.92, 0.92, 0.92},  {"black", 0.06, 0.06, 0.06},
                                        {"pink", 0.95, 0.45, 0.65},   {"cyan", 0.10, 0.70, 0.75}};
  return p;
}

std::string rgba(const Colour& c) {
  std::ostringstream s;
  s << c.r << " " << c.g << " " << c.b << " 1";
  return s.str();
}

struct Builder {
  std::ostringstream geoms;
  int n = 0;
  void box(const Eigen::Vector3d& c, const Eigen::Vector3d& size, double yaw, const Colour& col) {
    geoms << "<geom name=\"g" << n++ << "\" type=\"box\" pos=\"" << c.x() << " " << c.y() << " "
          << c.z() << "\" size=\"" << 0.5 * size.x() << " " << 0.5 * size.y() << " "
          << 0.5 * size.z() << "\" euler=\"0 0 " << yaw * 180.0 / M_PI << "\" rgba=\"" << rgba(col)
          << "\"/>\n";
  }
  // A cylinder of radius r and length len along its axis: vertical, or lying along yaw.
  void cylinder(const Eigen::Vector3d& c, double r, double len, double yaw, bool lying,
                const Colour& col) {
    geoms << "<geom name=\"g" << n++ << "\" type=\"cylinder\" pos=\"" << c.x() << " " << c.y()
          << " " << c.z() << "\" size=\"" << r << " " << 0.5 * len << "\" zaxis=\""
          << (lying ? std::cos(yaw) : 0.0) << " " << (lying ? std::sin(yaw) : 0.0) << " "
          << (lying ? 0.0 : 1.0) << "\" rgba=\"" << rgba(col) << "\"/>\n";
  }
};

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Footprint radius of an object on the table [m].
double footRadius(const ClutterObject& o) {
  return 0.5 * std::hypot(o.size_m.x(), o.size_m.y());
}

}  // namespace

const std::vector<std::string>& clutterSceneTypes() {
  static const std::vector<std::string> t = {"touching", "stacked", "lying", "mugs", "labels"};
  return t;
}

Result<ClutterView> renderClutterView(std::uint64_t seed) {
  std::mt19937_64 rng(seed * 7919 + 17);
  ClutterView view;
  view.scene_type = clutterSceneTypes()[seed % clutterSceneTypes().size()];
  const auto& pal = palette();
  auto pick = [&](int avoid = -1) {
    int k = 0;
    do
      k = static_cast<int>(rng() % pal.size());
    while (k == avoid);
    return k;
  };
  Builder b;
  const int count = 4 + static_cast<int>(rng() % 7);  // 4-10 objects
  std::vector<ClutterObject> objs;
  std::vector<std::pair<int, int>> geoms;  // per object, its geoms g<first> .. g<last - 1>
  // Free places on the table (rejection sampling); `touch` places next to the previous object.
  auto place = [&](ClutterObject& o, bool touch) {
    for (int tries = 0; tries < 200; ++tries) {
      Eigen::Vector2d xy(uniform(rng, -0.32, 0.32), uniform(rng, -0.22, 0.22));
      if (touch && !objs.empty()) {
        const ClutterObject& p = objs.back();
        const double a = uniform(rng, 0.0, 2.0 * M_PI);
        xy = p.center_world_m.head<2>() +
             (footRadius(p) + 0.5 * std::min(o.size_m.x(), o.size_m.y())) *
                 Eigen::Vector2d(std::cos(a), std::sin(a));
      }
      bool free = std::fabs(xy.x()) < 0.5 && std::fabs(xy.y()) < 0.32;
      for (const ClutterObject& q : objs)
        if (!q.on_other)
          free = free && ((q.center_world_m.head<2>() - xy).norm() >
                          (touch && &q == &objs.back() ? 0.3 : 1.0) *
                              (footRadius(q) + footRadius(o) + (touch ? 0.0 : 0.01)));
      if (free) {
        o.center_world_m.head<2>() = xy;
        return true;
      }
    }
    return false;
  };
  for (int k = 0; k < count; ++k) {
    ClutterObject o;
    const int c0 = pick();
    o.colors = {pal[c0].name};
    o.yaw_rad = uniform(rng, 0.0, M_PI);
    const std::string& type = view.scene_type;
    // The scene type's feature on the first objects, everyday objects after them.
    const int kind = k < 2 ? (type == "lying"    ? 5
                              : type == "mugs"   ? 3
                              : type == "labels" ? 6
                                                 : 0)
                           : static_cast<int>(rng() % 5);
    double r = 0.0, h = 0.0;
    if (kind == 0) {  // box
      o.noun = "box";
      o.size_m = Eigen::Vector3d(uniform(rng, 0.08, 0.20), uniform(rng, 0.05, 0.10),
                                 uniform(rng, 0.04, 0.18));
      if (o.size_m.y() > o.size_m.x())
        std::swap(o.size_m.x(), o.size_m.y());
    } else {
      // Cylinders: radius and height ranges [m] of a can (1), cup (2), mug (3), bottle (4), a can
      // lying on its side (5) and a labelled can (6).
      struct Cyl {
        const char* noun;
        double r_lo, r_hi, h_lo, h_hi;
      };
      static const Cyl kCyl[] = {
          {"can", 0.03, 0.05, 0.08, 0.15},   {"cup", 0.035, 0.045, 0.07, 0.10},
          {"mug", 0.038, 0.045, 0.08, 0.10}, {"bottle", 0.03, 0.042, 0.18, 0.26},
          {"can", 0.03, 0.045, 0.09, 0.14},  {"can", 0.03, 0.05, 0.08, 0.15}};
      const Cyl& cy = kCyl[kind - 1];
      o.noun = cy.noun;
      o.lying = kind == 5;
      r = uniform(rng, cy.r_lo, cy.r_hi);
      h = uniform(rng, cy.h_lo, cy.h_hi);
    }
    if (o.noun != "box") {
      o.shape = ShapeClass::kCylinder;
      o.size_m = o.lying ? Eigen::Vector3d(h, 2 * r, 2 * r) : Eigen::Vector3d(2 * r, 2 * r, h);
    }
    const bool touch = type == "touching" && k % 2 == 1;
    if (!place(o, touch))
      continue;
    o.center_world_m.z() = kTableTopZ + 0.5 * o.size_m.z();
    const Eigen::Vector3d& c = o.center_world_m;
    const int first_geom = b.n;
    if (o.noun == "box") {
      b.box(c, o.size_m, o.yaw_rad, pal[c0]);
    } else if (o.lying) {
      b.cylinder(c, r, h, o.yaw_rad, true, pal[c0]);
    } else if (kind == 6) {
      // A label band of another colour between two of the can's colour (and for every other can
      // a lid of a third colour): a two- or three-colour object.
      const int c1 = pick(c0);
      const double band = 0.6 * h, rim = 0.5 * (h - band);
      b.cylinder(Eigen::Vector3d(c.x(), c.y(), kTableTopZ + 0.5 * rim), r, rim, 0, false, pal[c0]);
      b.cylinder(Eigen::Vector3d(c.x(), c.y(), kTableTopZ + rim + 0.5 * band), r, band, 0, false,
                 pal[c1]);
      b.cylinder(Eigen::Vector3d(c.x(), c.y(), kTableTopZ + rim + band + 0.5 * rim), r, rim, 0,
                 false, pal[c0]);
      o.colors = {pal[c1].name, pal[c0].name};
    } else if (o.noun == "cup" || o.noun == "mug") {
      // Open: a 4 mm wall of kWall boxes round a 5 mm bottom, the inside seen from above.
      constexpr int kWall = 24;
      constexpr double kThick = 0.004, kBottom = 0.005;
      for (int k = 0; k < kWall; ++k) {
        const double a = 2.0 * M_PI * k / kWall;
        const Eigen::Vector3d at(c.x() + (r - 0.5 * kThick) * std::cos(a),
                                 c.y() + (r - 0.5 * kThick) * std::sin(a), c.z());
        b.box(at, Eigen::Vector3d(kThick, 2.1 * r * std::tan(M_PI / kWall), h), a, pal[c0]);
      }
      b.cylinder(Eigen::Vector3d(c.x(), c.y(), kTableTopZ + 0.5 * kBottom), r - kThick, kBottom, 0,
                 false, pal[c0]);
      if (o.noun == "mug") {  // a handle of the mug's colour
        const Eigen::Vector3d dir(std::cos(o.yaw_rad), std::sin(o.yaw_rad), 0.0);
        b.box(c + (r + 0.008) * dir, Eigen::Vector3d(0.018, 0.01, 0.6 * h), o.yaw_rad, pal[c0]);
      }
    }
    objs.push_back(o);
    geoms.push_back({first_geom, b.n});
    // Stacked scenes: a smaller box on the first two objects that are boxes.
    if (type == "stacked" && o.noun == "box" && k < 4 && o.size_m.x() > 0.1) {
      ClutterObject top;
      top.noun = "box";
      const int ct = pick(c0);
      top.colors = {pal[ct].name};
      top.size_m =
          Eigen::Vector3d(uniform(rng, 0.05, 0.6 * o.size_m.x()),
                          uniform(rng, 0.04, 0.8 * o.size_m.y()), uniform(rng, 0.04, 0.08));
      if (top.size_m.y() > top.size_m.x())
        std::swap(top.size_m.x(), top.size_m.y());
      top.yaw_rad = o.yaw_rad;
      top.on_other = true;
      top.center_world_m =
          Eigen::Vector3d(c.x(), c.y(), c.z() + 0.5 * (o.size_m.z() + top.size_m.z()));
      b.box(top.center_world_m, top.size_m, top.yaw_rad, pal[ct]);
      objs.push_back(top);
      geoms.push_back({b.n - 1, b.n});
    }
  }
  // The camera: 0.5-3 m from a point of the table, 20-60 deg down, from the table's near side.
  const Eigen::Vector3d target(uniform(rng, -0.1, 0.1), uniform(rng, -0.08, 0.08), kTableTopZ);
  const double dist = uniform(rng, 0.5, 3.0), pitch = uniform(rng, 20.0, 60.0) * M_PI / 180.0;
  const double yaw = uniform(rng, -0.35, 0.35);
  const Eigen::Vector3d f(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                          -std::sin(pitch));  // forward
  const Eigen::Vector3d cam = target - dist * f;
  const Eigen::Vector3d x = f.cross(Eigen::Vector3d::UnitZ()).normalized(), y = x.cross(f);
  const double light = uniform(rng, 0.35, 0.8), ambient = uniform(rng, 0.2, 0.45);
  const Eigen::Vector2d light_dir(uniform(rng, -0.6, 0.6), uniform(rng, -0.6, 0.6));
  const double wood = uniform(rng, 0.8, 1.1);
  std::ostringstream xml;
  xml << "<mujoco model=\"clutter\">\n<visual><global offwidth=\"" << kWidth << "\" offheight=\""
      << kHeight << "\"/><quality offsamples=\"0\" shadowsize=\"0\"/>"
      << "<map znear=\"0.05\" zfar=\"60\"/><headlight ambient=\"" << ambient << " " << ambient
      << " " << ambient << "\" diffuse=\"0.3 0.3 0.3\" specular=\"0.1 0.1 0.1\"/></visual>\n"
      << "<statistic extent=\"1\" center=\"0 0 0.5\"/>\n<asset>\n"
      << "<texture name=\"carpet\" type=\"2d\" builtin=\"flat\" mark=\"random\" random=\"0.5\" "
         "rgb1=\"0.20 0.26 0.36\" markrgb=\"0.45 0.50 0.58\" width=\"512\" height=\"512\"/>\n"
      << "<material name=\"carpet\" texture=\"carpet\" texrepeat=\"12 12\"/>\n"
      << "<texture name=\"wood\" type=\"2d\" builtin=\"gradient\" mark=\"random\" random=\"0.15\" "
         "rgb1=\""
      << 0.66 * wood << " " << 0.50 * wood << " " << 0.32 * wood << "\" rgb2=\"" << 0.55 * wood
      << " " << 0.40 * wood << " " << 0.25 * wood
      << "\" markrgb=\"0.45 0.32 0.2\" width=\"512\" height=\"512\"/>\n"
      << "<material name=\"wood\" texture=\"wood\" texrepeat=\"4 3\"/>\n</asset>\n<worldbody>\n"
      << "<light directional=\"true\" pos=\"0 0 5\" dir=\"" << light_dir.x() << " " << light_dir.y()
      << " -1\" diffuse=\"" << light << " " << light << " " << light
      << "\" castshadow=\"false\"/>\n"
      << "<geom type=\"plane\" size=\"10 10 0.1\" material=\"carpet\"/>\n"
      << "<geom type=\"box\" pos=\"0 0 " << 0.5 * kTableTopZ << "\" size=\"0.6 0.4 "
      << 0.5 * kTableTopZ << "\" material=\"wood\"/>\n"
      << b.geoms.str() << "<camera name=\"cam\" pos=\"" << cam.x() << " " << cam.y() << " "
      << cam.z() << "\" xyaxes=\"" << x.x() << " " << x.y() << " " << x.z() << " " << y.x() << " "
      << y.y() << " " << y.z() << "\" fovy=\"" << kFovyDeg << "\"/>\n</worldbody>\n</mujoco>\n";
  char path[] = "/tmp/flyaware_clutter_XXXXXX.xml";
  const int fd = mkstemps(path, 4);
  if (fd < 0)
    return makeError(ErrorCode::kInvalidArgument, "cannot write the clutter scene");
  {
    const std::string text = xml.str();
    const bool ok = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    close(fd);
    if (!ok)
      return makeError(ErrorCode::kInvalidArgument, "cannot write the clutter scene");
  }
  char err[1000] = "";
  mjModel* m = mj_loadXML(path, nullptr, err, sizeof(err));
  std::remove(path);
  if (!m)
    return makeError(ErrorCode::kInvalidArgument, std::string("clutter scene: ") + err);
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  // Each object's pixels in view, not hidden behind another: rays through every kRayStride-th
  // pixel of each kRayStride-th row, each hit counting for kRayStride^2 pixels.
  {
    constexpr int kRayStride = 4;
    const double fpx = 0.5 * kHeight / std::tan(0.5 * kFovyDeg * M_PI / 180.0);
    std::vector<int> owner(m->ngeom, -1);
    for (std::size_t k = 0; k < geoms.size(); ++k)
      for (int g = geoms[k].first; g < geoms[k].second; ++g) {
        const int id = mj_name2id(m, mjOBJ_GEOM, ("g" + std::to_string(g)).c_str());
        if (id >= 0)
          owner[id] = static_cast<int>(k);
      }
    for (int row = kRayStride / 2; row < kHeight; row += kRayStride)
      for (int col = kRayStride / 2; col < kWidth; col += kRayStride) {
        const Eigen::Vector3d ray =
            f + (col - 0.5 * (kWidth - 1)) / fpx * x - (row - 0.5 * (kHeight - 1)) / fpx * y;
        const mjtNum pnt[3] = {cam.x(), cam.y(), cam.z()}, vec[3] = {ray.x(), ray.y(), ray.z()};
        int hit = -1;
        if (mj_ray(m, d, pnt, vec, nullptr, 1, -1, &hit) >= 0.0 && hit >= 0 && owner[hit] >= 0)
          objs[owner[hit]].visible_px += kRayStride * kRayStride;
      }
  }
  Result<std::unique_ptr<OffscreenRenderer>> r = OffscreenRenderer::create(m, kWidth, kHeight);
  if (!r) {
    mj_deleteData(d);
    mj_deleteModel(m);
    return r.error();
  }
  std::vector<unsigned char> rgb(3 * kWidth * kHeight);
  std::vector<float> depth(kWidth * kHeight);
  (*r)->capture(m, d, 0);
  (*r)->renderCaptured(rgb.data(), depth.data());
  const float zn = static_cast<float>(m->vis.map.znear * m->stat.extent);
  const float zf = static_cast<float>(m->vis.map.zfar * m->stat.extent);
  r.value().reset();
  mj_deleteData(d);
  mj_deleteModel(m);
  view.objects = objs;
  // Top row first, metric depth, then the sensor's artefacts.
  std::vector<std::uint8_t> img(rgb.size());
  std::vector<float> z(depth.size());
  for (int row = 0; row < kHeight; ++row) {
    const int src = (kHeight - 1 - row) * kWidth;
    std::copy_n(rgb.data() + 3 * src, 3 * kWidth, img.data() + 3 * row * kWidth);
    for (int c = 0; c < kWidth; ++c) {
      const float v = depth[src + c];
      z[row * kWidth + c] = v >= 1.0f ? 0.0f : zn * zf / (zf - v * (zf - zn));
    }
  }
  std::normal_distribution<float> n01(0.0f, 1.0f);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::vector<float> out(z.size(), 0.0f);
  for (int row = 0; row < kHeight; ++row)
    for (int c = 0; c < kWidth; ++c) {
      const int i = row * kWidth + c;
      float zi = z[i];
      if (!(zi > 0.0f))
        continue;
      // Holes where the stereo pair sees no texture: dark surfaces.
      const int bright = std::max({img[3 * i], img[3 * i + 1], img[3 * i + 2]});
      if (bright < 30 && u01(rng) < 0.7f)
        continue;
      // Flying pixels: at a depth edge, a pixel of the far side mixes with the near one.
      float nearest = zi;
      for (const int j : {i - 1, i + 1, i - kWidth, i + kWidth})
        if (j >= 0 && j < kWidth * kHeight && z[j] > 0.0f)
          nearest = std::min(nearest, z[j]);
      if (nearest < 0.95f * zi && u01(rng) < 0.5f)
        zi = nearest + u01(rng) * (zi - nearest);
      out[i] = zi + static_cast<float>(kSigmaAt1m) * zi * zi * n01(rng);
    }
  const double fy = 0.5 * kHeight / std::tan(0.5 * kFovyDeg * M_PI / 180.0);
  Result<perception::ColorCloud> cloud = perception::cloudFromRgbdMeters(
      kWidth, kHeight, img, out,
      perception::PinholeIntrinsics{fy, fy, 0.5 * (kWidth - 1), 0.5 * (kHeight - 1)});
  if (!cloud)
    return cloud.error();
  view.cloud = std::move(cloud).value();
  view.T_world_optical.linear() << x, -y, f;
  view.T_world_optical.translation() = cam;
  view.up_optical = view.T_world_optical.linear().transpose() * Eigen::Vector3d::UnitZ();
  return view;
}

namespace {

// The other objects of object i's noun and main colour.
std::vector<int> alikeOf(const ClutterView& view, int i) {
  std::vector<int> out;
  for (int j = 0; j < static_cast<int>(view.objects.size()); ++j)
    if (j != i && view.objects[j].noun == view.objects[i].noun &&
        view.objects[j].colors[0] == view.objects[i].colors[0])
      out.push_back(j);
  return out;
}

}  // namespace

std::string clutterPrompt(const ClutterView& view, int target) {
  const ClutterObject& t = view.objects.at(target);
  if (t.visible_px < kMinVisiblePx)
    return "";  // out of view or hidden: nothing in the frame to ground
  std::string colours = t.colors[0];
  if (t.colors.size() > 1)
    colours += " and " + t.colors[1];
  const std::vector<int> alike = alikeOf(view, target);
  const std::string base = "the " + colours + " " + t.noun;
  if (alike.empty())
    return base;
  if (alike.size() > 1)
    return "";
  const ClutterObject& o = view.objects[alike[0]];
  const double vt = t.size_m.prod(), vo = o.size_m.prod();
  if (vt > 1.6 * vo)
    return "the large " + colours + " " + t.noun;
  if (vo > 1.6 * vt)
    return "the small " + colours + " " + t.noun;
  // Left or right in the image: the camera's x.
  const Eigen::Isometry3d T_oc = view.T_world_optical.inverse();
  const double xt = (T_oc * t.center_world_m).x(), xo = (T_oc * o.center_world_m).x();
  if (std::fabs(xt - xo) > 0.1)
    return base + (xt < xo ? " on the left" : " on the right");
  // In front or behind: the distance from the camera.
  const double dt = (T_oc * t.center_world_m).norm(), d_o = (T_oc * o.center_world_m).norm();
  if (std::fabs(dt - d_o) > 0.15)
    return base + (dt < d_o ? " in front" : " behind");
  // Next to another object, one that its colour and noun name alone, touching the target
  // (within 3 cm) and far from the other one (20 cm).
  auto gap = [](const ClutterObject& a, const ClutterObject& b) {
    return (a.center_world_m.head<2>() - b.center_world_m.head<2>()).norm() - footRadius(a) -
           footRadius(b);
  };
  for (int j = 0; j < static_cast<int>(view.objects.size()); ++j) {
    const ClutterObject& r = view.objects[j];
    if (j == target || j == alike[0] || r.visible_px < kMinVisiblePx || gap(t, r) > 0.03 ||
        gap(o, r) < 0.2)
      continue;
    if (alikeOf(view, j).empty())
      return base + " next to the " + r.colors[0] + " " + r.noun;
  }
  return "";
}

}  // namespace flyaware::sim
