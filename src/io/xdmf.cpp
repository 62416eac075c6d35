#include "io/xdmf.hpp"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/errors.hpp"
#include "io/h5file.hpp"
#include "io/xml_text.hpp"

namespace vekta::io {
namespace fs = std::filesystem;
namespace {

/// The node fields of /frames, shape (F, N_E, N_B, N_B) each, in units of G_s (tensions) or
/// dimensionless (area dilation).
constexpr const char* kNodeFields[] = {"tension_max", "tension_min", "area_dilation"};

/// What the XDMF describes: sizes, frame times and which fields the run file holds.
struct FrameLayout {
  int n_elements = 0, n_b = 0;
  std::vector<double> t;            // /frames/t, units of 1/G
  std::vector<std::string> fields;  // of kNodeFields, those with one row per frame
  bool prestress = false;           // /frames/alpha, one value per frame
  double solver_unit_um = 0.0;      // 0 when the file does not record it
  int points() const { return n_elements * n_b * n_b; }
};

std::unique_ptr<H5File> open_for_writing(const std::string& path) {
  if (!fs::is_regular_file(path)) throw InputError(path, "file", "", "no such results file");
  try {
    return std::make_unique<H5File>(path, H5File::Mode::read_write);
  } catch (const std::runtime_error&) {
    throw InputError(path, "file", "",
                     "cannot open for writing (not an HDF5 file, read-only, or still being written "
                     "by a running vekta)");
  }
}

FrameLayout read_layout(const H5File& h5) {
  for (const char* d : {"/mesh/n_elements", "/mesh/n_b", "/frames/t", "/frames/x"})
    if (!h5.exists(d)) throw InputError(h5.path(), d, "", "not a results file with shape frames");
  FrameLayout l;
  l.n_elements = static_cast<int>(h5.read_doubles("/mesh/n_elements").at(0));
  l.n_b = static_cast<int>(h5.read_doubles("/mesh/n_b").at(0));
  l.t = h5.read_doubles("/frames/t");
  const hsize_t f = l.t.size(), ne = static_cast<hsize_t>(l.n_elements),
                nb = static_cast<hsize_t>(l.n_b);
  std::vector<hsize_t> shape;
  h5.read_doubles("/frames/x", &shape);
  if (f == 0 || shape != std::vector<hsize_t>{f, ne, nb, nb, 3})
    throw InputError(h5.path(), "/frames/x", "",
                     "shape is not (F, N_E, N_B, N_B, 3) with F = len(/frames/t) > 0");
  for (const char* name : kNodeFields) {
    const std::string d = std::string("/frames/") + name;
    if (!h5.exists(d)) continue;
    h5.read_doubles(d, &shape);
    if (shape == std::vector<hsize_t>{f, ne, nb, nb}) l.fields.emplace_back(name);
  }
  l.prestress = h5.exists("/frames/alpha") && h5.rows("/frames/alpha") == f;
  if (h5.exists("/units/solver_unit_um"))
    l.solver_unit_um = h5.read_doubles("/units/solver_unit_um").at(0);
  return l;
}

std::string frame_group(size_t k) {
  char name[40];
  std::snprintf(name, sizeof name, "/xdmf/frame_%06zu", k);
  return name;
}

/// /xdmf/quads, and per frame views of x (shape [N, 3]) and of each field (shape [N]); the
/// prestress alpha_k of frame k, one number, becomes a node field that reads alpha_k everywhere.
void write_views(H5File& h5, const FrameLayout& l) {
  h5.remove("/xdmf");
  const std::vector<int> quads = gll_quadrilaterals(l.n_elements, l.n_b);
  h5.write_ints("/xdmf/quads", quads.data(), {quads.size() / 4, 4});
  const hsize_t n = static_cast<hsize_t>(l.points()), ne = static_cast<hsize_t>(l.n_elements),
                nb = static_cast<hsize_t>(l.n_b);
  const std::vector<double> alpha =
      l.prestress ? h5.read_doubles("/frames/alpha") : std::vector<double>();
  for (size_t k = 0; k < l.t.size(); ++k) {
    const std::string g = frame_group(k);
    h5.write_view(g + "/x", {n, 3}, "/frames/x", {k, 0, 0, 0, 0}, {1, ne, nb, nb, 3});
    for (const std::string& name : l.fields)
      h5.write_view(g + "/" + name, {n}, "/frames/" + name, {k, 0, 0, 0}, {1, ne, nb, nb});
    if (l.prestress) h5.write_constant(g + "/prestress", {n}, alpha[k]);
  }
}

std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, r.ptr);
}

void data_item(std::ostream& os, const std::string& dims, const char* type, int precision,
               const std::string& ref) {
  os << "          <DataItem Dimensions=\"" << dims << "\" DataType=\"" << type << "\" Precision=\""
     << precision << "\" Format=\"HDF\">" << ref << "</DataItem>\n";
}

void node_attribute(std::ostream& os, const std::string& name, const std::string& file,
                    const std::string& group, int n) {
  os << "        <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
  data_item(os, std::to_string(n), "Float", 8, file + ":" + group + "/" + name);
  os << "        </Attribute>\n";
}

/// The XDMF 3 text: one Uniform grid per frame in a Temporal collection.
std::string xdmf_text(const FrameLayout& l, const std::string& h5_name) {
  const std::string file = xml_escaped(h5_name);
  const int n = l.points(), q = l.n_elements * (l.n_b - 1) * (l.n_b - 1);
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
     << "<!-- vekta: the shape frames of the results file beside this one, as views of its "
     << "/frames (nothing copied); geometry in the solver length unit (solver_unit_um), tensions "
     << "in units of G_s, prestress alpha. Regenerate with: vekta export RUN.h5 -->\n"
     << "<Xdmf Version=\"3.0\">\n  <Domain>\n";
  if (l.solver_unit_um > 0.0)
    os << "    <Information Name=\"solver_unit_um\" Value=\"" << number(l.solver_unit_um)
       << "\"/>\n";
  os << "    <Grid Name=\"surface\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (size_t k = 0; k < l.t.size(); ++k) {
    const std::string g = frame_group(k);
    os << "      <Grid Name=\"" << g.substr(6) << "\" GridType=\"Uniform\">\n"
       << "        <Time Value=\"" << number(l.t[k]) << "\"/>\n"
       << "        <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << q
       << "\" NodesPerElement=\"4\">\n";
    data_item(os, std::to_string(q) + " 4", "Int", 4, file + ":/xdmf/quads");
    os << "        </Topology>\n        <Geometry GeometryType=\"XYZ\">\n";
    data_item(os, std::to_string(n) + " 3", "Float", 8, file + ":" + g + "/x");
    os << "        </Geometry>\n";
    for (const std::string& name : l.fields) node_attribute(os, name, file, g, n);
    if (l.prestress) node_attribute(os, "prestress", file, g, n);
    os << "      </Grid>\n";
  }
  os << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return os.str();
}

}  // namespace

std::string xdmf_path(const std::string& h5_path) {
  fs::path p(h5_path);
  if (p.extension() == ".h5") return p.replace_extension(".xdmf").string();
  return h5_path + ".xdmf";
}

std::vector<int> gll_quadrilaterals(int n_elements, int n_b) {
  std::vector<int> q;
  q.reserve(static_cast<size_t>(4 * n_elements * (n_b - 1) * (n_b - 1)));
  for (int e = 0; e < n_elements; ++e)
    for (int j = 0; j + 1 < n_b; ++j)
      for (int i = 0; i + 1 < n_b; ++i) {
        const int node = e * n_b * n_b + j * n_b + i;
        q.insert(q.end(), {node, node + 1, node + n_b + 1, node + n_b});
      }
  return q;
}

XdmfExport export_xdmf(const std::string& h5_path) {
  XdmfExport out;
  out.xdmf_path = xdmf_path(h5_path);
  FrameLayout layout;
  {
    const std::unique_ptr<H5File> h5 = open_for_writing(h5_path);
    layout = read_layout(*h5);
    write_views(*h5, layout);
  }
  std::ofstream f(out.xdmf_path);
  f << xdmf_text(layout, fs::path(h5_path).filename().string());
  if (!f) throw InputError(out.xdmf_path, "file", "", "cannot write the XDMF file");
  out.frames = static_cast<int>(layout.t.size());
  out.points = layout.points();
  out.cells = layout.n_elements * (layout.n_b - 1) * (layout.n_b - 1);
  out.fields = layout.fields;
  if (layout.prestress) out.fields.emplace_back("prestress");
  return out;
}

}  // namespace vekta::io
