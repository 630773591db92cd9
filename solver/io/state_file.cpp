#include "io/state_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/atomic_output.hpp"
#include "io/hdf5_file.hpp"

namespace hydem {
namespace {

// An array of N-vectors as N columns of a dataset, and back.
template <int N>
std::vector<double> flatten(const std::vector<Eigen::Matrix<double, N, 1>>& a) {
  std::vector<double> v(N * a.size());
  for (std::size_t k = 0; k < a.size(); ++k)
    for (int c = 0; c < N; ++c) v[N * k + c] = a[k][c];
  return v;
}

template <int N = 3>
std::vector<Eigen::Matrix<double, N, 1>> unflatten(const std::vector<double>& v) {
  std::vector<Eigen::Matrix<double, N, 1>> a(v.size() / N);
  for (std::size_t k = 0; k < a.size(); ++k)
    for (int c = 0; c < N; ++c) a[k][c] = v[N * k + c];
  return a;
}

std::vector<double> flatten(const Mat3& m) {
  std::vector<double> v(9);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) v[3 * r + c] = m(r, c);
  return v;
}

Mat3 unflatten_mat(const std::vector<double>& v) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = v[3 * r + c];
  return m;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : "\n") + x;
  return s;
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  std::string line;
  while (std::getline(ss, line)) v.push_back(line);
  return v;
}

// One per-pair history field as a dataset of n rows (N columns for an N-vector); a field
// shorter than n (never filled yet) is written as zeros.
template <int N>
void write_per_pair(h5::File& f, const std::string& name, const std::vector<Eigen::Matrix<double, N, 1>>& v,
                    std::size_t n) {
  f.write(name, v.size() == n ? flatten(v) : std::vector<double>(N * n, 0.0), N);
}
void write_per_pair(h5::File& f, const std::string& name, const std::vector<double>& v, std::size_t n) {
  f.write(name, v.size() == n ? v : std::vector<double>(n, 0.0));
}
template <int N>
void read_per_pair(h5::File& f, const std::string& name, std::vector<Eigen::Matrix<double, N, 1>>& v, std::size_t n) {
  v = unflatten<N>(f.read_f64(name, n, N));
}
void read_per_pair(h5::File& f, const std::string& name, std::vector<double>& v, std::size_t n) {
  v = f.read_f64(name, n);
}

void check_finite(const std::vector<double>& v, const std::string& file, const std::string& name) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]))
      throw Error(ExitCode::bad_input, file + ": dataset " + name + " has a non-finite value at entry " + std::to_string(k));
}

}  // namespace

void save_state(const std::string& path, const World& w, const StateData& meta) {
  check_writable(path);
  const std::string tmp = temporary_name(path);
  try {
    auto f = h5::File::create(tmp);
    const Particles& p = w.particles;
    f.attr("/", "format", std::string("hydem-state"));
    f.attr("/", "format_version", state_format_version);
    f.attr("/", "time", w.time);
    f.attr("/", "dt", w.dt);
    f.attr("/", "step", static_cast<std::int64_t>(w.step));

    f.group("/cell");
    f.write("/cell/H", flatten(w.cell.H), 3);
    f.write("/cell/H0", flatten(w.cell.H0), 3);
    f.write("/cell/L", flatten(w.cell.L), 3);

    f.group("/particles");
    f.attr("/particles", "group_names", join(meta.group_names));
    f.write("/particles/x", flatten(p.x), 3);
    f.write("/particles/v", flatten(p.v), 3);
    f.write("/particles/radius", p.radius);
    f.write("/particles/group", p.group);
    if (p.has_rotation()) f.write("/particles/omega", flatten(p.omega), 3);

    f.group("/contacts");
    const Pairs& c = w.pairs;
    std::vector<std::int32_t> shift(3 * c.size());
    for (std::size_t q = 0; q < c.size(); ++q)
      for (int a = 0; a < 3; ++a) shift[3 * q + a] = c.shift[q][a];
    f.write("/contacts/i", c.i);
    f.write("/contacts/j", c.j);
    f.write("/contacts/shift", shift, 3);
    // The per-pair history (core/pair_history.hpp), each field under its own name; an
    // always-allocated field no force step has filled yet is stored as zeros.
    for_each_history(c, [&](const char* name, const auto& v, HistoryStorage storage) {
      if (storage == HistoryStorage::when_used && v.size() != c.size()) return;
      write_per_pair(f, std::string("/contacts/") + name, v, c.size());
    });

    f.group("/neighbor");
    f.attr("/neighbor", "built", static_cast<std::int64_t>(w.neighbors.built ? 1 : 0));
    f.attr("/neighbor", "skin", w.neighbors.skin);
    f.attr("/neighbor", "builds", static_cast<std::int64_t>(w.neighbors.stats.builds));
    f.write("/neighbor/s_ref", flatten(w.neighbors.s_ref), 3);
    f.write("/neighbor/H_ref", flatten(w.neighbors.H_ref), 3);

    if (!meta.hydrates.empty()) {
      f.group("/hydrates");
      std::vector<std::uint32_t> part, pi, pj;
      std::vector<double> theta, ta;
      for (const auto& h : meta.hydrates) {
        part.push_back(h.particle);
        pi.push_back(h.parent_i);
        pj.push_back(h.parent_j);
        theta.push_back(h.theta);
        ta.push_back(h.tan_alpha);
      }
      f.write("/hydrates/particle", part);
      f.write("/hydrates/parent_i", pi);
      f.write("/hydrates/parent_j", pj);
      f.write("/hydrates/theta", theta);
      f.write("/hydrates/tan_alpha", ta);
    }

    if (!w.clumps.empty()) {
      const Clumps& cl = w.clumps;
      f.group("/clumps");
      std::vector<double> q4;
      for (const auto& q : cl.q) q4.insert(q4.end(), {q.w(), q.x(), q.y(), q.z()});
      std::vector<std::int32_t> img;
      for (const auto& i : cl.image) img.insert(img.end(), {i[0], i[1], i[2]});
      f.write("/clumps/X", flatten(cl.X), 3);
      f.write("/clumps/V", flatten(cl.V), 3);
      f.write("/clumps/L", flatten(cl.L), 3);
      f.write("/clumps/q", q4, 4);
      f.write("/clumps/inertia", flatten(cl.inertia), 3);
      f.write("/clumps/mass", cl.mass);
      f.write("/clumps/start", cl.start);
      f.write("/clumps/member", cl.member);
      f.write("/clumps/offset", flatten(cl.offset), 3);
      f.write("/clumps/image", img, 3);
    }

    f.group("/protocol");
    if (w.ledger.active) {  // energy ledger accumulators, for an exact resume
      const EnergyLedger& L = w.ledger;
      f.group("/ledger");
      f.attr("/ledger", "started", static_cast<std::int64_t>(L.started ? 1 : 0));
      f.attr("/ledger", "boundary_work", L.boundary_work);
      f.attr("/ledger", "friction_dissipation", L.friction_dissipation);
      f.attr("/ledger", "damping_dissipation", L.damping_dissipation);
      if (L.books_viscous) f.attr("/ledger", "viscous_dissipation", L.viscous_dissipation);
      f.attr("/ledger", "spring_change", L.spring_change);
      f.attr("/ledger", "start_energy", L.start_energy);
      f.write("/ledger/damping_split", std::vector<double>(L.damping_split.begin(), L.damping_split.end()));
    }
    for (const auto& [k, v] : meta.protocol) f.attr("/protocol", k, v);

    f.group("/provenance");
    const Provenance& pv = meta.provenance;
    f.attr("/provenance", "hydem_version", pv.hydem_version);
    f.attr("/provenance", "command", pv.command);
    f.attr("/provenance", "protocol", pv.protocol);
    f.attr("/provenance", "scene", pv.scene);
    f.attr("/provenance", "pipeline", pv.pipeline);
    f.attr("/provenance", "seed", pv.seed);
    f.attr("/provenance", "threads", pv.threads);
    f.close();
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  commit_output(tmp, path);
  write_xdmf(path, w.particles.size(), w.particles.has_rotation());
}

StateData load_state(const std::string& path, World& w, const std::vector<std::string>& scene_groups) {
  auto f = h5::File::open_read(path);
  if (!f.has_attr("/", "format") || f.attr_string("/", "format") != "hydem-state")
    throw Error(ExitCode::bad_input, path + ": not a hydem state file (attribute /format missing)");
  const std::int64_t version = f.attr_i64("/", "format_version");
  if (version > state_format_version)
    throw Error(ExitCode::bad_input, path + ": format_version " + std::to_string(version) +
                                         " is newer than this hydem reads (" + std::to_string(state_format_version) +
                                         "); upgrade hydem");
  if (version < 1) throw Error(ExitCode::bad_input, path + ": format_version " + std::to_string(version) + " is invalid");
  if (!f.exists("/cell/H")) throw Error(ExitCode::bad_input, path + ": state has no cell (/cell/H missing)");

  StateData meta;
  w = World();
  w.time = f.attr_f64("/", "time");
  w.dt = f.attr_f64("/", "dt");
  w.step = static_cast<std::uint64_t>(f.attr_i64("/", "step"));
  w.cell.H = unflatten_mat(f.read_f64("/cell/H", 3, 3));
  w.cell.H0 = unflatten_mat(f.read_f64("/cell/H0", 3, 3));
  w.cell.L = unflatten_mat(f.read_f64("/cell/L", 3, 3));
  check_finite(f.read_f64("/cell/H", 3, 3), path, "/cell/H");
  if (!(w.cell.H.determinant() > 0)) throw Error(ExitCode::bad_input, path + ": /cell/H has non-positive volume");

  const std::size_t n = f.rows("/particles/radius");
  Particles& p = w.particles;
  const auto x = f.read_f64("/particles/x", n, 3);
  const auto v = f.read_f64("/particles/v", n, 3);
  check_finite(x, path, "/particles/x");
  check_finite(v, path, "/particles/v");
  p.x = unflatten(x);
  p.v = unflatten(v);
  p.radius = f.read_f64("/particles/radius", n);
  for (std::size_t k = 0; k < n; ++k)
    if (!(p.radius[k] > 0) || !std::isfinite(p.radius[k]))
      throw Error(ExitCode::bad_input, path + ": /particles/radius[" + std::to_string(k) + "] must be positive and finite");
  p.group = f.read_u16("/particles/group", n);
  p.f.assign(n, Vec3::Zero());
  p.mass.assign(n, 0.0);
  p.inv_mass.assign(n, 0.0);
  p.material.assign(n, 0);
  if (f.exists("/particles/omega")) {
    p.allocate_rotation();
    p.omega = unflatten(f.read_f64("/particles/omega", n, 3));
  }
  meta.group_names = split_lines(f.attr_string("/particles", "group_names"));
  for (std::size_t k = 0; k < n; ++k)
    if (p.group[k] >= meta.group_names.size())
      throw Error(ExitCode::bad_input, path + ": /particles/group[" + std::to_string(k) + "] names no group");
  if (!scene_groups.empty()) {
    std::vector<std::uint16_t> map(meta.group_names.size());
    for (std::size_t g = 0; g < meta.group_names.size(); ++g) {
      std::size_t hit = scene_groups.size();
      for (std::size_t s = 0; s < scene_groups.size(); ++s)
        if (scene_groups[s] == meta.group_names[g]) hit = s;
      if (hit == scene_groups.size())
        throw Error(ExitCode::bad_input, path + ": particle group '" + meta.group_names[g] + "' is not defined by the scene");
      map[g] = static_cast<std::uint16_t>(hit);
    }
    for (auto& g : p.group) g = map[g];
  }

  const std::size_t m = f.rows("/contacts/i");
  Pairs& c = w.pairs;
  c.i = f.read_u32("/contacts/i", m);
  c.j = f.read_u32("/contacts/j", m);
  const auto shift = f.read_i32("/contacts/shift", m, 3);
  c.shift.resize(m);
  for (std::size_t q = 0; q < m; ++q) {
    c.shift[q] = Vec3i(shift[3 * q], shift[3 * q + 1], shift[3 * q + 2]);
    if (c.i[q] >= n || c.j[q] >= n || c.i[q] >= c.j[q])
      throw Error(ExitCode::bad_input, path + ": /contacts row " + std::to_string(q) + " has invalid particle ids");
  }
  if (const std::size_t q = first_slot_out_of_order(c, n); q < m)  // the order the force gather relies on
    throw Error(ExitCode::bad_input, path + ": /contacts row " + std::to_string(q) +
                                         " is out of order (rows must be sorted by i, then j, without repeats)");
  for_each_history(c, [&](const char* name, auto& v, HistoryStorage storage) {
    const std::string dataset = std::string("/contacts/") + name;
    if (storage == HistoryStorage::stored || f.exists(dataset))
      read_per_pair(f, dataset, v, m);
    else
      v.clear();  // zeros_if_absent: zeros once the pair store is finished; when_used: left to its effect
  });
  // Branch vectors, so observables of a loaded state are those of the saved step (the
  // kernel recomputes them, and the forces, before they are used for motion).
  c.branch.resize(m);
  for (std::size_t q = 0; q < m; ++q) c.branch[q] = branch_of_slot(w, q);

  w.neighbors.built = f.attr_i64("/neighbor", "built") != 0;
  w.neighbors.skin = f.attr_f64("/neighbor", "skin");
  if (f.has_attr("/neighbor", "builds")) w.neighbors.stats.builds = static_cast<std::size_t>(f.attr_i64("/neighbor", "builds"));
  w.neighbors.H_ref = unflatten_mat(f.read_f64("/neighbor/H_ref", 3, 3));
  w.neighbors.s_ref = unflatten(f.read_f64("/neighbor/s_ref", w.neighbors.built ? n : h5::File::any, 3));

  if (f.exists("/hydrates/particle")) {
    const std::size_t nh = f.rows("/hydrates/particle");
    const auto part = f.read_u32("/hydrates/particle", nh);
    const auto pi = f.read_u32("/hydrates/parent_i", nh);
    const auto pj = f.read_u32("/hydrates/parent_j", nh);
    const auto theta = f.read_f64("/hydrates/theta", nh);
    const auto ta = f.read_f64("/hydrates/tan_alpha", nh);
    for (std::size_t k = 0; k < nh; ++k) {
      if (part[k] >= n || pi[k] >= n || pj[k] >= n)
        throw Error(ExitCode::bad_input, path + ": /hydrates row " + std::to_string(k) + " names a particle that does not exist");
      meta.hydrates.push_back({part[k], pi[k], pj[k], theta[k], ta[k]});
    }
  }
  if (f.exists("/ledger")) {  // values only: the scene's energy_ledger effect activates them on a resume
    EnergyLedger& L = w.ledger;
    L.started = f.attr_i64("/ledger", "started") != 0;
    L.boundary_work = f.attr_f64("/ledger", "boundary_work");
    L.friction_dissipation = f.attr_f64("/ledger", "friction_dissipation");
    L.damping_dissipation = f.attr_f64("/ledger", "damping_dissipation");
    L.viscous_dissipation =
        f.has_attr("/ledger", "viscous_dissipation") ? f.attr_f64("/ledger", "viscous_dissipation") : 0.0;
    L.spring_change = f.attr_f64("/ledger", "spring_change");
    L.start_energy = f.attr_f64("/ledger", "start_energy");
    if (f.exists("/ledger/damping_split")) {  // absent in states written before the split
      const auto split = f.read_f64("/ledger/damping_split", ledger_parts);
      std::copy(split.begin(), split.end(), L.damping_split.begin());
    }
  }
  if (f.exists("/clumps/X")) {
    Clumps& cl = w.clumps;
    const std::size_t nc = f.rows("/clumps/X");
    cl.X = unflatten(f.read_f64("/clumps/X", nc, 3));
    cl.V = unflatten(f.read_f64("/clumps/V", nc, 3));
    cl.L = unflatten(f.read_f64("/clumps/L", nc, 3));
    const auto q4 = f.read_f64("/clumps/q", nc, 4);
    for (std::size_t k = 0; k < nc; ++k) cl.q.emplace_back(q4[4 * k], q4[4 * k + 1], q4[4 * k + 2], q4[4 * k + 3]);
    cl.inertia = unflatten(f.read_f64("/clumps/inertia", nc, 3));
    cl.mass = f.read_f64("/clumps/mass", nc);
    cl.start = f.read_u32("/clumps/start", nc + 1);
    const std::size_t ne = f.rows("/clumps/member");
    cl.member = f.read_u32("/clumps/member", ne);
    cl.offset = unflatten(f.read_f64("/clumps/offset", ne, 3));
    const auto img = f.read_i32("/clumps/image", ne, 3);
    for (std::size_t e = 0; e < ne; ++e) cl.image.emplace_back(img[3 * e], img[3 * e + 1], img[3 * e + 2]);
    cl.F.assign(nc, Vec3::Zero());
    cl.T.assign(nc, Vec3::Zero());
    w.clump_of.assign(n, -1);
    for (std::size_t k = 0; k < nc; ++k)
      for (Index e = cl.start[k]; e < cl.start[k + 1]; ++e) {
        if (e >= ne || cl.member[e] >= n)
          throw Error(ExitCode::bad_input, path + ": /clumps row " + std::to_string(k) + " names a particle that does not exist");
        w.clump_of[cl.member[e]] = static_cast<std::int32_t>(k);
      }
  }
  if (f.exists("/protocol")) {
    for (const auto& name : f.attr_names("/protocol")) meta.protocol[name] = f.attr_f64("/protocol", name);
  }

  Provenance& pv = meta.provenance;
  pv.hydem_version = f.attr_string("/provenance", "hydem_version");
  pv.command = f.attr_string("/provenance", "command");
  pv.protocol = f.attr_string("/provenance", "protocol");
  pv.scene = f.attr_string("/provenance", "scene");
  pv.pipeline = f.attr_string("/provenance", "pipeline");
  pv.seed = f.attr_i64("/provenance", "seed");
  pv.threads = f.attr_i64("/provenance", "threads");
  return meta;
}

void write_xdmf(const std::string& h5_path, std::size_t n, bool with_omega) {
  std::string base = h5_path;
  if (base.size() > 3 && base.substr(base.size() - 3) == ".h5") base.resize(base.size() - 3);
  const std::string xmf = base + ".xmf";
  const std::string file = h5_path.substr(h5_path.find_last_of('/') == std::string::npos ? 0 : h5_path.find_last_of('/') + 1);
  const std::string tmp = temporary_name(xmf);
  {
    std::ofstream o(tmp);
    if (!o) throw io_error(xmf, "cannot write XDMF sidecar");
    const auto item = [&](const std::string& ds, int cols, const char* type, int prec) {
      o << "        <DataItem Dimensions=\"" << n << (cols ? " " + std::to_string(cols) : std::string()) << "\" NumberType=\""
        << type << "\" Precision=\"" << prec << "\" Format=\"HDF\">" << file << ":" << ds << "</DataItem>\n";
    };
    o << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n    <Grid Name=\"particles\" GridType=\"Uniform\">\n";
    o << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n";
    o << "      <Geometry GeometryType=\"XYZ\">\n";
    item("/particles/x", 3, "Float", 8);
    o << "      </Geometry>\n";
    o << "      <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    item("/particles/radius", 0, "Float", 8);
    o << "      </Attribute>\n      <Attribute Name=\"group\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    item("/particles/group", 0, "UInt", 2);
    o << "      </Attribute>\n      <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
    item("/particles/v", 3, "Float", 8);
    o << "      </Attribute>\n";
    if (with_omega) {
      o << "      <Attribute Name=\"omega\" AttributeType=\"Vector\" Center=\"Node\">\n";
      item("/particles/omega", 3, "Float", 8);
      o << "      </Attribute>\n";
    }
    o << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    if (!o) throw io_error(xmf, "cannot write XDMF sidecar (disk full?)");
  }
  commit_output(tmp, xmf);
}

}  // namespace hydem
