// compare_runs A B TOLERANCE: compares two scene output folders frame by
// frame. Exit 0 when they agree, 1 when they differ, 2 on unreadable input.
//
//   fluid.pvd, bodies.pvd   the same frame files at the same times (text)
//   each frame (.vtp, .pvtp) the same particle count; positions matched by id
//                           (fluid) or by index (bodies): max |x_A - x_B|;
//                           every point-data array: max |a_A - a_B|
//   probes.csv, bodies.csv  the same header and row count; max |difference|
//                           of every column
// TOLERANCE 0: everything must be equal bit for bit (as float/double values);
// otherwise positions [m] (frames, and the x_/y_/z_ columns of bodies.csv)
// must agree within TOLERANCE, and the other quantities are only reported.

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPPolyDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Verdict {
  double tolerance = 0;
  bool differ = false;
  void check(const std::string& what, double difference, bool isPosition) {
    const bool bad = tolerance == 0 ? difference != 0 : (isPosition && !(difference <= tolerance));
    if (bad) differ = true;
    std::printf("%-44s max |difference| %.3g%s\n", what.c_str(), difference, bad ? "  <-- DIFFERS" : "");
  }
  void fail(const std::string& what) {
    differ = true;
    std::printf("%s  <-- DIFFERS\n", what.c_str());
  }
};

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// (time, file) of every data set of a .pvd.
std::vector<std::pair<double, std::string>> frameFiles(const std::string& pvd) {
  std::vector<std::pair<double, std::string>> files;
  const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator(); ++it)
    files.emplace_back(std::stod((*it)[1]), (*it)[2]);
  return files;
}

struct Frame {
  std::vector<double> points;  // x y z per point
  std::map<std::string, std::vector<double>> arrays;
  int components(const std::string& name) const { return name == "velocity" || name == "force" ? 3 : 1; }
};

Frame readFrame(const fs::path& path) {
  if (!fs::exists(path)) throw std::runtime_error("missing frame " + path.string());
  // .pvtp: a frame written in pieces by MPI ranks, read as one.
  vtkNew<vtkXMLPolyDataReader> serial;
  vtkNew<vtkXMLPPolyDataReader> pieces;
  vtkXMLReader* reader = path.extension() == ".pvtp" ? static_cast<vtkXMLReader*>(pieces.Get()) : serial.Get();
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkPolyData* data = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  Frame frame;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    double x[3];
    data->GetPoint(i, x);
    frame.points.insert(frame.points.end(), x, x + 3);
  }
  vtkPointData* pointData = data->GetPointData();
  for (int a = 0; a < pointData->GetNumberOfArrays(); ++a) {
    vtkDataArray* array = pointData->GetArray(a);
    if (!array || !array->GetName()) continue;
    auto& values = frame.arrays[array->GetName()];
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
      for (int c = 0; c < array->GetNumberOfComponents(); ++c) values.push_back(array->GetComponent(i, c));
  }
  return frame;
}

/// Order of B's points matching A's: by "id" when both have it.
std::vector<std::size_t> matchOrder(const Frame& a, const Frame& b) {
  const std::size_t n = a.points.size() / 3;
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  const auto ia = a.arrays.find("id"), ib = b.arrays.find("id");
  if (ia == a.arrays.end() || ib == b.arrays.end()) return order;
  std::map<double, std::size_t> where;
  for (std::size_t i = 0; i < ib->second.size(); ++i) where[ib->second[i]] = i;
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = where.find(ia->second[i]);
    if (it == where.end()) throw std::runtime_error("particle id " + std::to_string(ia->second[i]) + " only in A");
    order[i] = it->second;
  }
  return order;
}

void compareSeries(const fs::path& a, const fs::path& b, const std::string& pvd, Verdict& verdict) {
  const bool inA = fs::exists(a / pvd), inB = fs::exists(b / pvd);
  if (!inA && !inB) return;
  if (inA != inB) return verdict.fail(pvd + " exists in only one folder");
  const auto files = frameFiles(readText(a / pvd)), filesB = frameFiles(readText(b / pvd));
  if (files.size() != filesB.size()) return verdict.fail(pvd + ": frame counts differ");
  double time = 0, position = 0;
  std::map<std::string, double> arrays;
  for (std::size_t f = 0; f < files.size(); ++f) {
    const std::string& file = files[f].second;
    if (filesB[f].second != file) return verdict.fail(pvd + ": frame names differ");
    time = std::max(time, std::abs(files[f].first - filesB[f].first));
    const Frame fa = readFrame(a / file), fb = readFrame(b / file);
    if (fa.points.size() != fb.points.size()) return verdict.fail(file + ": particle counts differ");
    const auto order = matchOrder(fa, fb);
    for (std::size_t i = 0; i < order.size(); ++i) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) d2 += std::pow(fa.points[3 * i + k] - fb.points[3 * order[i] + k], 2);
      position = std::max(position, std::sqrt(d2));
    }
    for (const auto& [name, va] : fa.arrays) {
      const auto it = fb.arrays.find(name);
      if (it == fb.arrays.end() || it->second.size() != va.size())
        return verdict.fail(file + ": array " + name + " differs in shape");
      const std::size_t width = va.size() / std::max<std::size_t>(order.size(), 1);
      double& worst = arrays[name];
      for (std::size_t i = 0; i < order.size(); ++i)
        for (std::size_t c = 0; c < width; ++c)
          worst = std::max(worst, std::abs(va[width * i + c] - it->second[width * order[i] + c]));
    }
  }
  std::printf("%s: %zu frames\n", pvd.c_str(), files.size());
  verdict.check("  frame times [s]", time, false);
  verdict.check("  positions [m]", position, true);
  for (const auto& [name, worst] : arrays) verdict.check("  " + name, worst, false);
}

std::vector<std::vector<double>> readCsv(const fs::path& path, std::string& header) {
  std::ifstream in(path);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

void compareCsv(const fs::path& a, const fs::path& b, const std::string& name, Verdict& verdict) {
  const bool inA = fs::exists(a / name), inB = fs::exists(b / name);
  if (!inA && !inB) return;
  if (inA != inB) return verdict.fail(name + " exists in only one folder");
  std::string headerA, headerB;
  const auto ra = readCsv(a / name, headerA), rb = readCsv(b / name, headerB);
  if (headerA != headerB) return verdict.fail(name + ": headers differ");
  if (ra.size() != rb.size())
    return verdict.fail(name + ": " + std::to_string(ra.size()) + " rows against " + std::to_string(rb.size()));
  std::vector<std::string> columns;
  std::stringstream fields(headerA);
  for (std::string column; std::getline(fields, column, ',');) columns.push_back(column);
  std::printf("%s: %zu rows\n", name.c_str(), ra.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    double worst = 0;
    for (std::size_t r = 0; r < ra.size(); ++r) {
      if (ra[r].size() != columns.size() || rb[r].size() != columns.size()) return verdict.fail(name + ": ragged row");
      worst = std::max(worst, std::abs(ra[r][c] - rb[r][c]));
    }
    const bool isPosition = name == "bodies.csv" && columns[c].size() > 2 && columns[c][1] == '_' &&
                            (columns[c][0] == 'x' || columns[c][0] == 'y' || columns[c][0] == 'z');
    verdict.check("  " + columns[c], worst, isPosition);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: compare_runs FOLDER_A FOLDER_B TOLERANCE (0: bit for bit)\n");
    return 2;
  }
  Verdict verdict;
  try {
    verdict.tolerance = std::stod(argv[3]);
    const fs::path a = argv[1], b = argv[2];
    if (!fs::exists(a / "fluid.pvd") || !fs::exists(b / "fluid.pvd"))
      throw std::runtime_error("no fluid.pvd in both folders");
    compareSeries(a, b, "fluid.pvd", verdict);
    compareSeries(a, b, "bodies.pvd", verdict);
    compareCsv(a, b, "probes.csv", verdict);
    compareCsv(a, b, "bodies.csv", verdict);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare_runs: %s\n", e.what());
    return 2;
  }
  std::printf("%s\n", verdict.differ ? "the runs differ" : "the runs agree");
  return verdict.differ ? 1 : 0;
}
