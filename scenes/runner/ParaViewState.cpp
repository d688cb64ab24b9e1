#include "ParaViewState.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "sph/output/AtomicFile.hpp"

namespace sph::scenes {

namespace {

/// Proxy ids of the state (any unique numbers do).
constexpr int kFluid = 1001;
constexpr int kBodies = 1002;
constexpr int kBoundary = 1003;
constexpr int kPressureColours = 2001;
constexpr int kSpeedColours = 2002;
constexpr int kFluidShown = 3001;
constexpr int kBodiesShown = 3002;
constexpr int kBoundaryShown = 3003;
constexpr int kPressureBar = 3501;
constexpr int kView = 4001;
constexpr int kLayout = 5001;
constexpr int kTimeKeeper = 6001;
constexpr int kAnimation = 6002;

/// Writes ParaView's XML for proxies and their properties.
class StateXml {
 public:
  void open(const char* group, const char* type, int id, int servers) {
    m_id = id;
    m_out << "    <Proxy group=\"" << group << "\" type=\"" << type << "\" id=\"" << id << "\" servers=\"" << servers
          << "\">\n";
  }
  void close() { m_out << "    </Proxy>\n"; }
  void values(const char* name, const std::vector<std::string>& elements) {
    head(name, elements.size());
    for (std::size_t k = 0; k < elements.size(); ++k)
      m_out << "        <Element index=\"" << k << "\" value=\"" << escaped(elements[k]) << "\"/>\n";
    m_out << "      </Property>\n";
  }
  void numbers(const char* name, const std::vector<double>& elements) {
    std::vector<std::string> text;
    for (const double x : elements) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.9g", x);
      text.emplace_back(buffer);
    }
    values(name, text);
  }
  void proxies(const char* name, const std::vector<int>& ids, bool inputPort = false) {
    head(name, ids.size());
    for (const int id : ids)
      m_out << "        <Proxy value=\"" << id << "\"" << (inputPort ? " output_port=\"0\"" : "") << "/>\n";
    m_out << "      </Property>\n";
  }
  void raw(const std::string& text) { m_out << text; }
  std::string text() const { return m_out.str(); }

  static std::string escaped(const std::string& s) {
    std::string out;
    for (const char c : s) {
      if (c == '&')
        out += "&amp;";
      else if (c == '<')
        out += "&lt;";
      else if (c == '>')
        out += "&gt;";
      else if (c == '"')
        out += "&quot;";
      else
        out += c;
    }
    return out;
  }

 private:
  void head(const char* name, std::size_t count) {
    m_out << "      <Property name=\"" << name << "\" id=\"" << m_id << "." << name << "\" number_of_elements=\""
          << count << "\">\n";
  }
  std::ostringstream m_out;
  int m_id = 0;
};

void reader(StateXml& xml, const char* type, int id, const std::filesystem::path& file) {
  xml.open("sources", type, id, 1);
  xml.values("FileName", {std::filesystem::absolute(file).lexically_normal().string()});
  xml.close();
}

/// ParaView's "Cool to Warm" over [low, high], never rescaled automatically.
void colourMap(StateXml& xml, int id, double low, double high, bool magnitude) {
  if (!(high > low)) high = low + 1;
  const double mid = 0.5 * (low + high);
  xml.open("lookup_tables", "PVLookupTable", id, 21);
  xml.numbers("RGBPoints", {low, 0.231, 0.298, 0.753, mid, 0.865, 0.865, 0.865, high, 0.706, 0.016, 0.150});
  xml.numbers("ColorSpace", {3});                  // diverging
  xml.numbers("AutomaticRescaleRangeMode", {-1});  // never: keep the run's range
  if (magnitude) xml.numbers("VectorMode", {0});   // magnitude
  xml.close();
}

void fluidDisplay(StateXml& xml, const ViewContent& view) {
  xml.open("representations", "GeometryRepresentation", kFluidShown, 21);
  xml.proxies("Input", {kFluid}, true);
  xml.values("Representation", {"Point Gaussian"});
  xml.numbers("GaussianRadius", {view.particleRadius});
  xml.values("ColorArrayName", {"", "", "", "0", "pressure"});
  xml.proxies("LookupTable", {kPressureColours});
  xml.numbers("Visibility", {1});
  xml.close();
  xml.open("representations", "ScalarBarWidgetRepresentation", kPressureBar, 21);
  xml.proxies("LookupTable", {kPressureColours});
  xml.values("Title", {"pressure [Pa]"});
  xml.values("ComponentTitle", {""});
  xml.numbers("Visibility", {1});
  xml.numbers("Enabled", {1});
  xml.close();
}

/// A display of one colour: the bodies' surfaces, the wall particles.
void solidDisplay(StateXml& xml, int id, int input, const char* representation, const std::vector<double>& colour,
                  double opacity) {
  xml.open("representations", "GeometryRepresentation", id, 21);
  xml.proxies("Input", {input}, true);
  xml.values("Representation", {representation});
  xml.values("ColorArrayName", {"", "", "", "", ""});
  xml.numbers("DiffuseColor", colour);
  xml.numbers("AmbientColor", colour);
  xml.numbers("Opacity", {opacity});
  xml.numbers("Visibility", {1});
  xml.close();
}

void bodyDisplays(StateXml& xml, const ViewContent& view) {
  if (view.bodies) solidDisplay(xml, kBodiesShown, kBodies, "Surface", {0.95, 0.55, 0.1}, 1.0);
  if (view.boundary) solidDisplay(xml, kBoundaryShown, kBoundary, "Points", {0.6, 0.6, 0.6}, 0.2);
}

/// Looks at the tank's centre from the front right, above, from a distance
/// that holds its diagonal.
void viewProxy(StateXml& xml, const ViewContent& view, const std::vector<int>& shown) {
  const Vec3 centre = Real(0.5) * (view.tank.lower + view.tank.upper);
  const double diagonal = double(view.tank.size().norm());
  const Vec3 direction = Vec3(0.55, -1.0, 0.6).normalized();
  const Vec3 eye = centre + Real(1.9 * diagonal) * direction;
  xml.open("views", "RenderView", kView, 21);
  xml.proxies("Representations", shown);
  xml.numbers("CameraPosition", {double(eye.x()), double(eye.y()), double(eye.z())});
  xml.numbers("CameraFocalPoint", {double(centre.x()), double(centre.y()), double(centre.z())});
  xml.numbers("CameraViewUp", {0, 0, 1});
  xml.numbers("CenterOfRotation", {double(centre.x()), double(centre.y()), double(centre.z())});
  xml.close();
}

/// The time keeper and the animation, which ParaView merges into its own:
/// the time slider then steps through the frames' times.
void timeProxies(StateXml& xml, const std::vector<int>& timeSources) {
  xml.open("misc", "TimeKeeper", kTimeKeeper, 16);
  xml.proxies("TimeSources", timeSources);
  xml.proxies("Views", {kView});
  xml.close();
  xml.open("animation", "AnimationScene", kAnimation, 16);
  xml.numbers("PlayMode", {2});  // snap to the time steps
  xml.proxies("TimeKeeper", {kTimeKeeper});
  xml.proxies("ViewModules", {kView});
  xml.close();
  xml.open("misc", "ViewLayout", kLayout, 1);
  xml.raw("      <Layout number_of_elements=\"1\">\n        <Item direction=\"0\" fraction=\"0.5\" view=\"" +
          std::to_string(kView) + "\"/>\n      </Layout>\n");
  xml.close();
}

void collections(StateXml& xml, const ViewContent& view) {
  auto item = [](int id, const char* name) {
    return "      <Item id=\"" + std::to_string(id) + "\" name=\"" + name + "\"/>\n";
  };
  std::string sources = item(kFluid, "fluid.pvd"), shown = item(kFluidShown, "fluid.pvd display");
  if (view.bodies) sources += item(kBodies, "bodies.pvd"), shown += item(kBodiesShown, "bodies.pvd display");
  if (view.boundary) sources += item(kBoundary, "boundary.vtp"), shown += item(kBoundaryShown, "boundary.vtp display");
  const auto collection = [](const char* name, const std::string& items) {
    return "    <ProxyCollection name=\"" + std::string(name) + "\">\n" + items + "    </ProxyCollection>\n";
  };
  // In this order: a layout registered after its view is not given it (the
  // GUI then shows an empty layout; tried with ParaView 5.11).
  xml.raw(
      collection("timekeeper", item(kTimeKeeper, "TimeKeeper1")) +
      collection("animation", item(kAnimation, "AnimationScene1")) + collection("layouts", item(kLayout, "Layout #1")) +
      collection("lookup_tables",
                 item(kPressureColours, "pressure.PVLookupTable") + item(kSpeedColours, "velocity.PVLookupTable")) +
      collection("scalar_bars", item(kPressureBar, "ScalarBarWidgetRepresentation1")) + collection("sources", sources) +
      collection("representations", shown) + collection("views", item(kView, "RenderView1")));
}

}  // namespace

std::pair<double, double> robustRange(std::vector<double> values) {
  if (values.empty()) return {0, 0};
  const auto rank = [&](double q) {
    const auto k = static_cast<std::size_t>(std::llround(q * double(values.size() - 1)));
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
    return values[k];
  };
  const double low = rank(0.01);
  const double high = rank(0.99);
  return {low, high};
}

void ColourRanges::add(const Simulation& sim) {
  // Split among processes: the ranges of a sample, every k-th particle of
  // each process (k the same on all, so that each particle counts alike),
  // gathered from all: a colour map needs no more.
  constexpr std::uint64_t kSampleSize = 1 << 16;
  const std::uint64_t total = sim.globalFluidCount();
  const std::size_t stride = sim.holdsPart() ? std::size_t(std::max<std::uint64_t>(1, total / kSampleSize)) : 1;
  std::vector<double> pressure, speed;
  for (std::size_t i = 0; i < sim.fluidCount(); i += stride) {
    pressure.push_back(double(sim.pressures()[i]));
    speed.push_back(double(sim.velocities()[i].norm()));
  }
  const auto p = robustRange(sim.gatherValues(pressure));
  const auto s = robustRange(sim.gatherValues(speed));
  if (m_frames++ == 0) {
    m_pressure[0] = p.first, m_pressure[1] = p.second, m_speed[0] = s.first, m_speed[1] = s.second;
    return;
  }
  m_pressure[0] = std::min(m_pressure[0], p.first);
  m_pressure[1] = std::max(m_pressure[1], p.second);
  m_speed[0] = std::min(m_speed[0], s.first);
  m_speed[1] = std::max(m_speed[1], s.second);
}

std::string paraViewState(const ViewContent& view) {
  StateXml xml;
  xml.raw(
      "<?xml version=\"1.0\"?>\n<!-- Written by the run. Open it in ParaView with File, Load State, or paraview with "
      "the state option. -->\n"
      "<ParaView>\n  <ServerManagerState version=\"5.11.0\">\n");
  reader(xml, "PVDReader", kFluid, view.folder / "fluid.pvd");
  std::vector<int> shown{kFluidShown, kPressureBar}, timeSources{kFluid};
  if (view.bodies) {
    reader(xml, "PVDReader", kBodies, view.folder / "bodies.pvd");
    shown.push_back(kBodiesShown);
    timeSources.push_back(kBodies);
  }
  if (view.boundary) {
    reader(xml, "XMLPolyDataReader", kBoundary, view.folder / "boundary.vtp");
    shown.push_back(kBoundaryShown);
  }
  colourMap(xml, kPressureColours, view.ranges.pressureLow(), view.ranges.pressureHigh(), false);
  colourMap(xml, kSpeedColours, view.ranges.speedLow(), view.ranges.speedHigh(), true);
  fluidDisplay(xml, view);
  bodyDisplays(xml, view);
  viewProxy(xml, view, shown);
  timeProxies(xml, timeSources);
  collections(xml, view);
  xml.raw("  </ServerManagerState>\n</ParaView>\n");
  return xml.text();
}

void writeParaViewState(const ViewContent& view) {
  output::writeFileAtomically(view.folder / "view.pvsm", paraViewState(view));
}

}  // namespace sph::scenes
