// icebond.World: a world of one's own over the C++ API of docs/api.md (btx::IceWorld, a bonded
// ice sheet, Bullet bodies in ice contact, a floater from a definition file), stepped in C++ with
// the GIL released; the particle arrays as read-only NumPy views of the C++ storage (no copy).
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bullet_ext/hull_body.h"
#include "bullet_ext/ice_world.h"
#include "common/validation.h"
#include "floater/floater.h"
#include "ice/bond_failure.h"
#include "ice/bond_system.h"
#include "ice/ice_feed.h"
#include "ice/ice_sheet.h"
#include "ice/lattice_stability.h"
#include "ice/material.h"
#include "mooring/mooring_system.h"
#include "runtime/scene_common.h"

namespace py = pybind11;
using namespace icebond;

namespace {

using Vec3 = std::array<double, 3>;
Eigen::Vector3d toEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

// A material from keywords over a default (ice or steel): youngs_modulus, poisson_ratio, density,
// restitution, friction.
ice::Material materialFrom(ice::Material m, const py::dict& fields) {
  for (auto [key, value] : fields) {
    const std::string k = py::str(key);
    const double v = value.cast<double>();
    if (k == "youngs_modulus")
      m.youngsModulus = v;
    else if (k == "poisson_ratio")
      m.poissonRatio = v;
    else if (k == "density")
      m.density = v;
    else if (k == "restitution")
      m.restitution = v;
    else if (k == "friction")
      m.friction = v;
    else
      throw ParameterError("unknown material field '" + k +
                           "' (known: youngs_modulus, poisson_ratio, density, restitution, friction)");
  }
  m.validate();
  return m;
}

ice::Material namedMaterial(const py::object& material) {
  if (material.is_none()) return ice::defaultSteel();
  if (py::isinstance<py::str>(material)) {
    const std::string name = material.cast<std::string>();
    if (name == "steel") return ice::defaultSteel();
    if (name == "ice") return ice::defaultIce();
    throw ParameterError("material '" + name + "': give 'steel', 'ice' or a dict of its fields");
  }
  return materialFrom(ice::defaultSteel(), material.cast<py::dict>());
}

class World {
 public:
  World(double dt, const Vec3& gravity, bool water, double waterLevel, double waterDensity,
        const Vec3& current, double dragCoefficient, bool periodicX, bool periodicY,
        const std::array<double, 2>& boxLower, const std::array<double, 2>& boxUpper, int threads)
      : m_threads(threads) {
    btx::IceWorldConfig wc;
    wc.timeStep = dt;
    wc.particles.gravity = toEigen(gravity);
    wc.particles.water.enabled = water;
    wc.particles.water.level = waterLevel;
    wc.particles.water.density = waterDensity;
    wc.particles.water.current = toEigen(current);
    wc.particles.water.dragCoefficient = dragCoefficient;
    wc.particles.periodic.periodicX = periodicX;
    wc.particles.periodic.periodicY = periodicY;
    wc.particles.periodic.lower = {boxLower[0], boxLower[1]};
    wc.particles.periodic.upper = {boxUpper[0], boxUpper[1]};
    wc.validate();
    if (threads < 0)
      throw ParameterError("parameter 'threads' = " + std::to_string(threads) + " must be >= 0");
    m_world = std::make_unique<btx::IceWorld>(wc);
    m_world->particles().setMaterial(0, ice::defaultIce());
  }

  btx::IceWorld& world() { return *m_world; }

  void setMaterial(int index, const py::dict& fields) {
    if (index < 0 || index > 65535)
      throw ParameterError("material index " + std::to_string(index) + " is not in [0, 65535]");
    m_world->particles().setMaterial(std::uint16_t(index), materialFrom(ice::defaultIce(), fields));
  }

  // A Bullet body in ice contact; returns its handle (an index into bodies()).
  int addBody(const std::string& shape, const std::vector<double>& size, const std::string& kind, double mass,
              const Vec3& position, const py::object& material) {
    auto needs = [&](std::size_t n, const char* what) {
      if (size.size() != n) throw ParameterError("shape '" + shape + "' takes size = " + what);
      for (double s : size)
        if (!(s > 0)) throw ParameterError("shape '" + shape + "': every size must be > 0");
    };
    std::unique_ptr<btCollisionShape> s;
    if (shape == "cylinder-z") {
      needs(2, "(radius, half_height)");
      s = std::make_unique<btCylinderShapeZ>(btVector3(size[0], size[0], size[1]));
    } else if (shape == "box") {
      needs(3, "(half_x, half_y, half_z)");
      s = std::make_unique<btBoxShape>(btVector3(size[0], size[1], size[2]));
    } else if (shape == "sphere") {
      needs(1, "(radius,)");
      s = std::make_unique<btSphereShape>(size[0]);
    } else {
      throw ParameterError("shape '" + shape + "' is not one of: cylinder-z, box, sphere");
    }
    btx::BodyKind k;
    if (kind == "static")
      k = btx::BodyKind::Static;
    else if (kind == "kinematic")
      k = btx::BodyKind::Kinematic;
    else if (kind == "dynamic")
      k = btx::BodyKind::Dynamic;
    else
      throw ParameterError("kind '" + kind + "' is not one of: static, kinematic, dynamic");
    if (k == btx::BodyKind::Dynamic ? !(mass > 0) : mass != 0)
      throw ParameterError("mass = " + std::to_string(mass) + " kg: a dynamic body needs mass > 0, others 0");
    btTransform pose;
    pose.setIdentity();
    pose.setOrigin(btVector3(position[0], position[1], position[2]));
    const ice::Material m = namedMaterial(material);
    m_bodies.push_back(&m_world->createBody(std::move(s), k, mass, pose, &m));
    return int(m_bodies.size()) - 1;
  }

  // A floater from a definition file (docs/floaters.md; "arctic-spar": the shipped one), its loads
  // (hydrostatics, drag, radiation, mooring) as the scenes add them; returns its body handle.
  int addFloater(const std::string& file, const std::string& mooringModel, double settle, bool nonlinear,
                 const std::vector<double>& initialPosition, const py::object& material) {
    if (m_hull) throw ParameterError("this world has a floater already (one per world)");
    if (initialPosition.size() != 6)
      throw ParameterError("initial_position takes 6 values (surge..yaw, m and rad)");
    scenes::FloaterLoadOptions lo;
    if (mooringModel == "catenary")
      lo.mooringModel = mooring::MooringModel::QuasiStaticCatenary;
    else if (mooringModel == "lumped-mass")
      lo.mooringModel = mooring::MooringModel::LumpedMass;
    else
      throw ParameterError("mooring '" + mooringModel + "' is not one of: catenary, lumped-mass");
    lo.mooringSettle = settle;
    lo.nonlinearHydrostatics = nonlinear;
    const ice::Material m = namedMaterial(material);
    {
      py::gil_scoped_release nogil;  // a BEM floater's coefficients take a while
      const scenes::FloaterModel model =
          scenes::prepareFloater(scenes::readFloaterFile(scenes::resolveFloaterFile(file)));
      btx::HullBodyDef def = scenes::floaterHullDef(model, &m);
      for (int k = 0; k < 6; ++k) def.initialPosition(k) = initialPosition[k];
      m_hull = &btx::HullBody::create(*m_world, def);
      scenes::addFloaterLoads(*m_hull, model, lo);
    }
    m_mooring = m_hull->findLoad<mooring::MooringSystem>();
    m_bodies.push_back(&m_hull->body());
    return int(m_bodies.size()) - 1;
  }

  py::dict addIceSheet(double thickness, int layers, const std::array<double, 2>& origin, double lengthX,
                       double widthY, int perRow, int rows, bool floating, double bottomZ, int material,
                       const py::dict& bond) {
    refuseWhileViewed("add an ice sheet");
    ice::IceSheetSpec spec;
    spec.thickness = thickness;
    spec.layers = layers;
    spec.origin = {origin[0], origin[1]};
    spec.lengthX = lengthX;
    spec.widthY = widthY;
    spec.perRow = perRow;
    spec.rows = rows;
    spec.floating = floating;
    spec.bottomZ = bottomZ;
    spec.material = std::uint16_t(material);
    for (auto [key, value] : bond) {
      const std::string k = py::str(key);
      const double v = value.cast<double>();
      if (k == "youngs_modulus")
        spec.bond.youngsModulus = v;
      else if (k == "poisson_ratio")
        spec.bond.poissonRatio = v;
      else if (k == "radius_multiplier")
        spec.bond.radiusMultiplier = v;
      else if (k == "tensile_strength")
        spec.bond.tensileStrength = v;
      else if (k == "shear_strength")
        spec.bond.shearStrength = v;
      else if (k == "damping_ratio")
        spec.bond.dampingRatio = v;
      else
        throw ParameterError("unknown bond field '" + k +
                             "' (known: youngs_modulus, poisson_ratio, radius_multiplier, "
                             "tensile_strength, shear_strength, damping_ratio)");
    }
    spec.validate();
    if (!m_bonds) {
      m_bonds = std::make_shared<ice::BondSystem>();
      m_world->particles().addInteraction(m_bonds);
    }
    const ice::IceSheetInfo info = ice::buildIceSheet(m_world->particles(), *m_bonds, spec);
    m_sheets.push_back(info);
    py::dict d;
    d["sheet"] = m_sheets.size() - 1;
    d["first_particle"] = info.firstParticle;
    d["particles"] = info.particleCount;
    d["first_bond"] = info.firstBond;
    d["bonds"] = info.bondCount;
    d["diameter"] = info.diameter;
    d["layers"] = info.layers;
    d["rows"] = info.rows;
    d["per_row"] = info.perRow;
    d["bottom_z"] = info.bottomZ;
    d["top_z"] = info.topZ;
    d["freeboard"] = info.freeboard;
    d["mass"] = info.mass;
    return d;
  }

  // The ice feed (ice/ice_feed.h) on a sheet: its upstream columns driven at `speed`, new columns
  // inserted behind them, particles beyond the removal limits removed. The particle arrays then change
  // size as the world steps: they are given room ahead (see step), so a view's memory stays valid.
  void addFeed(std::size_t sheet, double speed, int drivenColumns, bool pushAlongXOnly, bool insert,
               double removeBeyondX, double removeBeyondAbsY) {
    if (m_feed) throw ParameterError("this world has an ice feed already (one per world)");
    if (sheet >= m_sheets.size())
      throw ParameterError("no ice sheet " + std::to_string(sheet) + " in this world (it has " +
                           std::to_string(m_sheets.size()) + ")");
    refuseWhileViewed("add an ice feed");
    ice::IceFeedConfig fc;
    fc.speed = speed;
    fc.drivenColumns = drivenColumns;
    fc.pushAlongXOnly = pushAlongXOnly;
    fc.insert = insert;
    fc.removeBeyondX = removeBeyondX;
    fc.removeBeyondAbsY = removeBeyondAbsY;
    auto feed = std::make_shared<ice::IceFeed>(fc, m_bonds);
    feed->attachSheet(m_world->particles(), m_sheets[sheet]);
    m_world->particles().addInteraction(feed);
    m_feed = feed;
    makeRoom();
  }
  const ice::IceFeed* feed() const { return m_feed.get(); }

  // Replaces every particle's position or velocity (n x 3, or one row for all).
  void setVectors(std::vector<Eigen::Vector3d>& target,
                  const py::array_t<double, py::array::c_style | py::array::forcecast>& v, const char* what) {
    const std::size_t n = target.size();
    if (v.ndim() == 1 && v.shape(0) == 3) {
      for (auto& x : target) x = {v.at(0), v.at(1), v.at(2)};
      return;
    }
    if (v.ndim() != 2 || std::size_t(v.shape(0)) != n || v.shape(1) != 3)
      throw ParameterError(std::string(what) + ": give an array of shape (" + std::to_string(n) +
                           ", 3) or (3,)");
    auto r = v.unchecked<2>();
    for (std::size_t i = 0; i < n; ++i) target[i] = {r(i, 0), r(i, 1), r(i, 2)};
  }

  double stableTimeStep(double fraction) {
    if (!m_bonds) throw ParameterError("stable_time_step: the world has no bonds (add an ice sheet first)");
    return ice::stableLatticeTimeStep(m_world->particles(), *m_bonds, fraction);
  }

  // n steps in C++ without the GIL; Ctrl-C is seen between chunks of steps (KeyboardInterrupt).
  void step(long n) {
    if (n < 0) throw ParameterError("step: n = " + std::to_string(n) + " must be >= 0");
    const int before = scenes::threadCount();
    if (m_threads > 0) scenes::setThreadCount(m_threads);
    try {
      constexpr long kChunk = 1000;
      for (long done = 0; done < n;) {
        const long chunk = std::min(kChunk, n - done);
        long stepped = 0;
        {
          py::gil_scoped_release nogil;
          // with a feed, a step may append a column: never beyond the arrays' capacity, so they never move
          while (stepped < chunk && hasRoom()) {
            m_world->step();
            ++stepped;
          }
        }
        done += stepped;
        if (stepped < chunk) {
          refuseWhileViewed(("grow the particle arrays for the feed's next column (after " +
                             std::to_string(done) + " of " + std::to_string(n) + " steps)")
                                .c_str());
          makeRoom();
        }
        if (done < n && PyErr_CheckSignals() != 0) throw py::error_already_set();
      }
    } catch (...) {
      if (m_threads > 0) scenes::setThreadCount(before);
      throw;
    }
    if (m_threads > 0) scenes::setThreadCount(before);
  }

  // room for the feed's next column in every particle array (one column per step at most)
  bool hasRoom() const {
    if (!m_feed) return true;
    const auto& st = m_world->particles().store();
    const std::size_t need = st.size() + std::max<std::size_t>(m_feed->columnSize(), 1) + 64;
    return st.position.capacity() >= need && st.velocity.capacity() >= need &&
           st.angularVelocity.capacity() >= need && st.radius.capacity() >= need && st.id.capacity() >= need;
  }
  void makeRoom() {
    auto& st = m_world->particles().store();
    st.reserve(2 * (st.size() + m_feed->columnSize()) + 256);
  }

  btRigidBody& body(int handle) const {
    if (handle < 0 || handle >= int(m_bodies.size()))
      throw ParameterError("no body " + std::to_string(handle) + " in this world (it has " +
                           std::to_string(m_bodies.size()) + ")");
    return *m_bodies[handle];
  }

  btx::HullBody& hull() const {
    if (!m_hull) throw ParameterError("this world has no floater (add_floater)");
    return *m_hull;
  }
  mooring::MooringSystem* mooringSystem() const { return m_mooring; }
  ice::BondSystem* bonds() const { return m_bonds.get(); }

  // Break events since the previous call (all of them the first time).
  py::object breakEvents() {
    py::list rows;
    if (m_bonds) {
      const auto& ev = m_bonds->events();
      for (std::size_t k = m_eventCursor; k < ev.size(); ++k) {
        const auto& e = ev[k];
        rows.append(py::make_tuple(e.time, e.first, e.second, e.position.x(), e.position.y(), e.position.z(),
                                   ice::bondFailureModeName(e.mode), e.sigma, e.tau));
      }
      m_eventCursor = ev.size();
    }
    py::module_ np = py::module_::import("numpy");
    py::list dtype;
    for (const char* f :
         {"time_s", "particle_i", "particle_j", "x_m", "y_m", "z_m", "mode", "sigma_Pa", "tau_Pa"}) {
      const std::string name = f;
      const char* t = name.rfind("particle_", 0) == 0 ? "i8" : name == "mode" ? "U16" : "f8";
      dtype.append(py::make_tuple(name, t));
    }
    return np.attr("array")(rows, py::arg("dtype") = dtype);
  }

  // Read-only views alias the C++ vectors; a call that may reallocate them is refused while any is
  // alive (as NumPy refuses to resize an array that is viewed), so no view ever reads freed memory.
  void remember(const py::array& a) { m_views.emplace_back(py::handle(a)); }
  void refuseWhileViewed(const char* what) {
    std::vector<py::weakref> alive;
    for (auto& w : m_views)
      if (!w().is_none()) alive.push_back(w);
    m_views.swap(alive);
    if (!m_views.empty())
      throw py::buffer_error(
          std::string("cannot ") + what + " while " + std::to_string(m_views.size()) +
          " view(s) of the particle arrays exist: their memory would move; delete them first");
  }

 private:
  std::unique_ptr<btx::IceWorld> m_world;
  std::shared_ptr<ice::BondSystem> m_bonds;
  std::vector<btRigidBody*> m_bodies;
  btx::HullBody* m_hull = nullptr;
  mooring::MooringSystem* m_mooring = nullptr;
  std::size_t m_eventCursor = 0;
  std::vector<py::weakref> m_views;
  std::vector<ice::IceSheetInfo> m_sheets;
  std::shared_ptr<ice::IceFeed> m_feed;
  int m_threads = 0;
};

template <class T>
py::array readOnlyView(py::object owner, World& w, const T* data, std::vector<py::ssize_t> shape,
                       std::vector<py::ssize_t> strides) {
  // (a null pointer would make NumPy allocate: an empty world gets an empty copy)
  py::array a = data ? py::array_t<T>(shape, strides, data, owner) : py::array_t<T>(shape);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  if (data) w.remember(a);
  return a;
}

py::array vectorView(py::object self, std::vector<Eigen::Vector3d> ice::ParticleStore::*field) {
  World& w = self.cast<World&>();
  const auto& v = w.world().particles().store().*field;
  static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "Vector3d is three packed doubles");
  return readOnlyView<double>(self, w, v.empty() ? nullptr : v.data()->data(), {py::ssize_t(v.size()), 3},
                              {py::ssize_t(sizeof(Eigen::Vector3d)), py::ssize_t(sizeof(double))});
}

template <class T>
py::array scalarView(py::object self, const std::vector<T>& v) {
  World& w = self.cast<World&>();
  return readOnlyView<T>(self, w, v.empty() ? nullptr : v.data(), {py::ssize_t(v.size())},
                         {py::ssize_t(sizeof(T))});
}

py::tuple wrenchTuple(const btx::Wrench& wr) {
  py::array_t<double> f(3), t(3);
  for (int k = 0; k < 3; ++k) {
    f.mutable_at(k) = wr.force[k];
    t.mutable_at(k) = wr.torqueAboutCom[k];
  }
  return py::make_tuple(f, t);
}

py::array_t<double> vector6(const hydro::Vector6d& v) {
  py::array_t<double> a(6);
  for (int k = 0; k < 6; ++k) a.mutable_at(k) = v[k];
  return a;
}

}  // namespace

void bindWorld(py::module_& m) {
  py::class_<World>(
      m, "World",
      R"doc(A world of one's own: btx::IceWorld with ice particles, bonded sheets, Bullet bodies in ice
contact and a floater, stepped in C++ (docs/python.md, "Stepping a world").

World(dt=5e-5, gravity=(0, 0, -9.80665), water=False, water_level=0, water_density=1025,
      current=(0, 0, 0), drag_coefficient=0.5, periodic_x=False, periodic_y=False,
      box_lower=(0, 0), box_upper=(0, 0), threads=0)
Particle material 0 is the default ice (set_material changes it). Bodies are handles (ints).)doc")
      .def(py::init<double, const Vec3&, bool, double, double, const Vec3&, double, bool, bool,
                    const std::array<double, 2>&, const std::array<double, 2>&, int>(),
           py::arg("dt") = 5e-5, py::arg("gravity") = Vec3{0.0, 0.0, -9.80665}, py::arg("water") = false,
           py::arg("water_level") = 0.0, py::arg("water_density") = 1025.0,
           py::arg("current") = Vec3{0.0, 0.0, 0.0}, py::arg("drag_coefficient") = 0.5,
           py::arg("periodic_x") = false, py::arg("periodic_y") = false,
           py::arg("box_lower") = std::array<double, 2>{0.0, 0.0},
           py::arg("box_upper") = std::array<double, 2>{0.0, 0.0}, py::arg("threads") = 0)
      .def(
          "add_feed", &World::addFeed, py::arg("sheet") = 0, py::arg("speed") = 0.5,
          py::arg("driven_columns") = 2, py::arg("push_along_x_only") = false, py::arg("insert") = true,
          py::arg("remove_beyond_x") = 1e300, py::arg("remove_beyond_abs_y") = 1e300,
          R"doc(add_feed(sheet=0, speed=0.5, driven_columns=2, push_along_x_only=False, insert=True, remove_beyond_x=1e300, remove_beyond_abs_y=1e300): the ice feed on sheet `sheet` (add_ice_sheet's 'sheet'): its upstream columns driven at speed [m/s] along +x, new columns inserted behind them, particles beyond x (and |y|) removed [m]. The particle count then changes as the world steps.)doc")
      .def_property_readonly("fed_particles",
                             [](World& w) { return w.feed() ? w.feed()->fedParticles() : 0; })
      .def_property_readonly("removed_particles",
                             [](World& w) { return w.feed() ? w.feed()->removedParticles() : 0; })
      .def(
          "set_material", &World::setMaterial, py::arg("index") = 0, py::arg("fields") = py::dict(),
          R"doc(set_material(index=0, fields={}): particle material `index` from the default ice with fields replaced (youngs_modulus [Pa], poisson_ratio, density [kg/m^3], restitution, friction).)doc")
      .def(
          "add_body", &World::addBody, py::arg("shape"), py::arg("size"), py::arg("kind") = "static",
          py::arg("mass") = 0.0, py::arg("position") = Vec3{0, 0, 0}, py::arg("material") = py::none(),
          R"doc(add_body(shape, size, kind='static', mass=0, position=(0, 0, 0), material='steel') -> handle. shape: 'cylinder-z' (radius, half_height), 'box' (half extents), 'sphere' (radius,) [m]; kind: static, kinematic, dynamic (mass > 0 [kg]); material: 'steel', 'ice' or a dict of fields. Registered for ice contact.)doc")
      .def(
          "add_floater", &World::addFloater, py::arg("file") = "arctic-spar", py::arg("mooring") = "catenary",
          py::arg("settle") = 60.0, py::arg("nonlinear_hydrostatics") = false,
          py::arg("initial_position") = std::vector<double>(6, 0.0), py::arg("material") = py::none(),
          R"doc(add_floater(file='arctic-spar', mooring='catenary', settle=60, nonlinear_hydrostatics=False, initial_position=[0]*6, material='steel') -> handle. A floater from its definition file (docs/floaters.md) with its loads as the scenes add them; one per world.)doc")
      .def(
          "add_ice_sheet", &World::addIceSheet, py::arg("thickness") = 2.0, py::arg("layers") = 3,
          py::arg("origin") = std::array<double, 2>{0.0, 0.0}, py::arg("length_x") = 20.0,
          py::arg("width_y") = 10.0, py::arg("per_row") = 0, py::arg("rows") = 0, py::arg("floating") = true,
          py::arg("bottom_z") = 0.0, py::arg("material") = 0, py::arg("bond") = py::dict(),
          R"doc(add_ice_sheet(thickness=2, layers=3, origin=(0, 0), length_x=20, width_y=10, per_row=0, rows=0, floating=True, bottom_z=0, material=0, bond={}) -> dict (particles, bonds, diameter, ...). A bonded level-ice sheet (ice/ice_sheet.h); bond: youngs_modulus, poisson_ratio, radius_multiplier, tensile_strength, shear_strength, damping_ratio. Refused (BufferError) while views of the particle arrays exist.)doc")
      .def(
          "set_positions",
          [](World& w, const py::array_t<double, py::array::c_style | py::array::forcecast>& v) {
            w.setVectors(w.world().particles().store().position, v, "set_positions");
          },
          R"doc(set_positions(array (n, 3) or (3,)): every particle's centre [m].)doc")
      .def(
          "set_velocities",
          [](World& w, const py::array_t<double, py::array::c_style | py::array::forcecast>& v) {
            w.setVectors(w.world().particles().store().velocity, v, "set_velocities");
          },
          R"doc(set_velocities(array (n, 3) or (3,)): every particle's velocity [m/s].)doc")
      .def(
          "stable_time_step", &World::stableTimeStep, py::arg("fraction") = ice::kStableStepFraction,
          R"doc(stable_time_step(fraction=0.5) -> dt [s]: the fraction of the bonded lattice's stability limit (ice/lattice_stability.h).)doc")
      .def(
          "set_time_step", [](World& w, double dt) { w.world().setTimeStep(dt); }, py::arg("dt"),
          R"doc(set_time_step(dt): the internal step [s].)doc")
      .def_property_readonly("time_step", [](World& w) { return w.world().config().timeStep; })
      .def(
          "step", &World::step, py::arg("n") = 1,
          R"doc(step(n=1): n steps in C++ with the GIL released; Ctrl-C raises KeyboardInterrupt between chunks of 1000 steps.)doc")
      .def_property_readonly("time", [](World& w) { return w.world().time(); })
      .def_property_readonly("step_count", [](World& w) { return w.world().stepCount(); })
      .def_property_readonly("particle_count", [](World& w) { return w.world().particles().store().size(); })
      .def_property_readonly("positions",
                             [](py::object self) { return vectorView(self, &ice::ParticleStore::position); })
      .def_property_readonly("velocities",
                             [](py::object self) { return vectorView(self, &ice::ParticleStore::velocity); })
      .def_property_readonly(
          "angular_velocities",
          [](py::object self) { return vectorView(self, &ice::ParticleStore::angularVelocity); })
      .def_property_readonly("radii",
                             [](py::object self) {
                               return scalarView(self,
                                                 self.cast<World&>().world().particles().store().radius);
                             })
      .def_property_readonly("ids",
                             [](py::object self) {
                               return scalarView(self, self.cast<World&>().world().particles().store().id);
                             })
      .def(
          "intact_bonds",
          [](World& w) {
            // the bond store keeps broken bonds in place: the intact pairs are gathered (a copy)
            std::vector<std::uint32_t> pairs;
            if (auto* b = w.bonds()) {
              const auto& s = b->bonds();
              for (std::size_t k = 0; k < s.size(); ++k)
                if (s.status[k] == ice::BondStatus::Intact) {
                  pairs.push_back(s.first[k]);
                  pairs.push_back(s.second[k]);
                }
            }
            py::array_t<std::uint32_t> a({py::ssize_t(pairs.size() / 2), py::ssize_t(2)});
            std::copy(pairs.begin(), pairs.end(), a.mutable_data());
            return a;
          },
          R"doc(intact_bonds() -> uint32 array (k, 2): the particle indices of every intact bond (a copy).)doc")
      .def_property_readonly("broken_count",
                             [](World& w) { return w.bonds() ? w.bonds()->brokenCount() : 0; })
      .def_property_readonly("intact_count",
                             [](World& w) { return w.bonds() ? w.bonds()->intactCount() : 0; })
      .def(
          "break_events", &World::breakEvents,
          R"doc(break_events() -> structured array (time_s, particle_i, particle_j (ids), x_m, y_m, z_m, mode, sigma_Pa, tau_Pa) of the bonds broken since the previous call.)doc")
      .def(
          "ice_wrench", [](World& w, int body) { return wrenchTuple(w.world().iceWrench(w.body(body))); },
          py::arg("body"),
          R"doc(ice_wrench(body) -> (force [N], torque about the centre of mass [N m]) of the ice on the body in the last step.)doc")
      .def(
          "ice_contact_count", [](World& w, int body) { return w.world().iceContactCount(w.body(body)); },
          py::arg("body"),
          R"doc(ice_contact_count(body) -> particles touching the body in the last step.)doc")
      .def(
          "body_position",
          [](World& w, int body) {
            const btVector3 p = w.body(body).getWorldTransform().getOrigin();
            return py::make_tuple(p.x(), p.y(), p.z());
          },
          py::arg("body"), R"doc(body_position(body) -> (x, y, z) of the body's frame [m].)doc")
      .def(
          "hull_state",
          [](World& w) {
            const hydro::HullState& s = w.hull().state();
            py::dict d;
            d["time"] = s.time;
            d["position"] = vector6(s.position);
            d["velocity"] = vector6(s.velocity);
            d["ice_wrench"] = vector6(w.hull().iceWrench());
            d["load_wrench"] = vector6(w.hull().loadWrench());
            return d;
          },
          R"doc(hull_state() -> dict: time [s], position and velocity (6: surge..yaw, m and rad), ice_wrench and load_wrench (6) of the floater.)doc")
      .def(
          "line_tensions",
          [](World& w) {
            w.hull();
            auto* ms = w.mooringSystem();
            py::array_t<double> t(ms ? ms->lineCount() : 0);
            for (int k = 0; ms && k < ms->lineCount(); ++k) t.mutable_at(k) = ms->topTension(k);
            return t;
          },
          R"doc(line_tensions() -> the mooring lines' top tensions [N] (0 once a line failed).)doc");
}
