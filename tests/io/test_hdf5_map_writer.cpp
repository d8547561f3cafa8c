// io::Hdf5MapWriter: time series of 2D maps (the DEM's coarse-grained stress maps) in HDF5.
#include <gtest/gtest.h>

#include <fstream>
#include <span>
#include <string>
#include <vector>

#include "io_test_support.hpp"
#include "rheochaos/io/hdf5_map_writer.hpp"

namespace rheochaos::io {
namespace {

const std::vector<std::string> names{"sigma_xy", "pressure"};

std::vector<double> centres(std::size_t n, double step) {
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = (static_cast<double>(i) + 0.5) * step;
  return c;
}

// A recognisable value of quantity q in map m at cell (ix, iy).
double value(std::size_t q, std::size_t m, std::size_t ix, std::size_t iy) {
  return 1000.0 * static_cast<double>(q) + static_cast<double>(m) + 0.01 * static_cast<double>(ix) +
         1e-4 * static_cast<double>(iy);
}

void append_map(Hdf5MapWriter& writer, std::size_t m, double t) {
  const std::size_t nx = writer.nx(), ny = writer.ny();
  std::vector<std::vector<double>> values(writer.quantities().size(), std::vector<double>(nx * ny));
  for (std::size_t q = 0; q < values.size(); ++q) {
    for (std::size_t iy = 0; iy < ny; ++iy) {
      for (std::size_t ix = 0; ix < nx; ++ix) values[q][iy * nx + ix] = value(q, m, ix, iy);
    }
  }
  std::vector<std::span<const double>> spans(values.begin(), values.end());
  writer.append(t, spans);
}

TEST(Hdf5MapWriter, WritesAndReadsBackEveryMapAndAttribute) {
  io_test::TempDir dir("maps");
  const auto path = dir / "stress_maps.h5";
  const auto x = centres(5, 2.0), y = centres(3, 1.5);  // nx = 5 != ny = 3: catches a transposed layout
  {
    Hdf5MapWriter writer(path, x, y, names, {{"phi", 0.8}, {"cells", std::int64_t{15}}, {"command", std::string("dem shear")}});
    for (std::size_t m = 0; m < 4; ++m) append_map(writer, m, 0.25 * static_cast<double>(m));
    EXPECT_EQ(writer.maps(), 4u);
    writer.set_attribute({"t_final", 0.75});
    writer.close();
  }
  const auto file = read_map_file(path);
  ASSERT_EQ(file.nx(), 5u);
  ASSERT_EQ(file.ny(), 3u);
  ASSERT_EQ(file.maps(), 4u);
  EXPECT_EQ(file.x, x);
  EXPECT_EQ(file.y, y);
  EXPECT_EQ(file.t, (std::vector<double>{0.0, 0.25, 0.5, 0.75}));
  ASSERT_EQ(file.quantities.size(), 2u);
  EXPECT_EQ(file.quantities[0].first, "sigma_xy");
  EXPECT_EQ(file.quantities[1].first, "pressure");
  for (std::size_t q = 0; q < 2; ++q) {
    const auto* v = file.quantity(names[q]);
    ASSERT_NE(v, nullptr);
    ASSERT_EQ(v->size(), 4u * 3u * 5u);
    for (std::size_t m = 0; m < 4; ++m) {
      for (std::size_t iy = 0; iy < 3; ++iy) {
        for (std::size_t ix = 0; ix < 5; ++ix) EXPECT_EQ((*v)[(m * 3 + iy) * 5 + ix], value(q, m, ix, iy));
      }
    }
  }
  EXPECT_EQ(file.quantity("w"), nullptr);
  const auto& a = file.attributes;
  EXPECT_EQ(find_attribute(a, "phi"), AttributeValue(0.8));
  EXPECT_EQ(find_attribute(a, "cells"), AttributeValue(std::int64_t{15}));
  EXPECT_EQ(find_attribute(a, "command"), AttributeValue(std::string("dem shear")));
  EXPECT_EQ(find_attribute(a, "t_final"), AttributeValue(0.75));
  EXPECT_EQ(find_attribute(a, "format"), AttributeValue(std::string("rheochaos-maps")));
  EXPECT_EQ(find_attribute(a, "quantities"), AttributeValue(std::string("sigma_xy,pressure")));
  for (const char* key : {"rheochaos_version", "git", "hdf5_version"}) {
    ASSERT_TRUE(find_attribute(a, key).has_value()) << key;
    EXPECT_FALSE(to_text(*find_attribute(a, key)).empty()) << key;
  }
}

TEST(Hdf5MapWriter, RejectsBadMapsBackwardTimeAndBadQuantities) {
  io_test::TempDir dir("maps-bad");
  const auto x = centres(4, 1.0), y = centres(2, 1.0);
  Hdf5MapWriter writer(dir / "m.h5", x, y, names, {});
  const std::vector<double> eight(8, 1.0), seven(7, 1.0);
  EXPECT_THROW(writer.append(0.0, {eight}), std::invalid_argument);          // one map for two quantities
  EXPECT_THROW(writer.append(0.0, {eight, seven}), std::invalid_argument);   // wrong size
  writer.append(1.0, {eight, eight});
  EXPECT_THROW(writer.append(0.5, {eight, eight}), std::invalid_argument);  // backwards in time
  EXPECT_EQ(writer.maps(), 1u);
  const std::vector<double> none;
  EXPECT_THROW(Hdf5MapWriter(dir / "a.h5", none, y, names, {}), std::invalid_argument);
  EXPECT_THROW(Hdf5MapWriter(dir / "b.h5", x, y, {}, {}), std::invalid_argument);
  EXPECT_THROW(Hdf5MapWriter(dir / "c.h5", x, y, {"p", "p"}, {}), std::invalid_argument);
  EXPECT_THROW(Hdf5MapWriter(dir / "d.h5", x, y, {"t"}, {}), std::invalid_argument);
  EXPECT_THROW(Hdf5MapWriter(dir / "e.h5", x, y, {"a/b"}, {}), std::invalid_argument);
  EXPECT_THROW((void)read_map_file(dir / "missing.h5"), std::runtime_error);
}

TEST(Hdf5MapWriter, ReopenDropsMapsAfterTheCheckpointAndAppends) {
  io_test::TempDir dir("maps-reopen");
  const auto path = dir / "stress_maps.h5";
  const auto x = centres(4, 1.0), y = centres(3, 1.0);
  {
    Hdf5MapWriter writer(path, x, y, names, {{"rate", 0.01}});
    for (std::size_t m = 0; m < 6; ++m) append_map(writer, m, static_cast<double>(m));  // t = 0..5
  }
  {
    auto writer = Hdf5MapWriter::reopen(path, 2.5, 4, 3, names);  // keeps t = 0, 1, 2
    EXPECT_EQ(writer.maps(), 3u);
    append_map(writer, 10, 3.0);
    EXPECT_THROW(append_map(writer, 11, 2.0), std::invalid_argument);  // before the last kept map
  }
  const auto file = read_map_file(path);
  ASSERT_EQ(file.maps(), 4u);
  EXPECT_EQ(file.t, (std::vector<double>{0.0, 1.0, 2.0, 3.0}));
  const auto& s = *file.quantity("sigma_xy");
  const auto& p = *file.quantity("pressure");
  EXPECT_EQ(s[(2 * 3 + 1) * 4 + 3], value(0, 2, 3, 1));   // kept map 2
  EXPECT_EQ(p[(3 * 3 + 2) * 4 + 0], value(1, 10, 0, 2));  // the appended one
  EXPECT_EQ(find_attribute(file.attributes, "rate"), AttributeValue(0.01));
  // a checkpoint time equal to a map's time keeps that map
  EXPECT_EQ(Hdf5MapWriter::reopen(path, 3.0, 4, 3, names).maps(), 4u);
  // resume to before the first map leaves an empty, still valid file
  EXPECT_EQ(Hdf5MapWriter::reopen(path, -1.0, 4, 3, names).maps(), 0u);
  EXPECT_EQ(read_map_file(path).maps(), 0u);
  EXPECT_THROW((void)Hdf5MapWriter::reopen(path, 3.0, 3, 4, names), std::runtime_error);  // transposed grid
  EXPECT_THROW((void)Hdf5MapWriter::reopen(path, 3.0, 4, 3, {"sigma_xy"}), std::runtime_error);
  EXPECT_THROW((void)Hdf5MapWriter::reopen(dir / "missing.h5", 3.0, 4, 3, names), std::runtime_error);
}

TEST(Hdf5MapWriter, EveryAppendIsOnDiskBeforeTheNext) {
  // flushed after every append: another reader sees each complete map while the writer is open
  io_test::TempDir dir("maps-flush");
  const auto path = dir / "m.h5";
  Hdf5MapWriter writer(path, centres(3, 1.0), centres(2, 1.0), names, {});
  for (std::size_t m = 0; m < 3; ++m) {
    append_map(writer, m, static_cast<double>(m));
    const auto file = read_map_file(path);
    ASSERT_EQ(file.maps(), m + 1);
    EXPECT_EQ((*file.quantity("pressure"))[(m * 2 + 1) * 3 + 2], value(1, m, 2, 1));
  }
}

const char* python = "/usr/bin/python3";

TEST(H5pyReadback, MapFileHasTheDocumentedLayout) {
  io_test::TempDir dir("h5py-maps");
  if (io_test::run_shell(std::string(python) + " -c 'import h5py, numpy'", dir.path()).exit_code != 0) {
    GTEST_SKIP() << "h5py not available for " << python;
  }
  const auto path = dir / "stress_maps.h5";
  {
    Hdf5MapWriter writer(path, centres(5, 2.0), centres(3, 1.5), names, {{"phi", 0.8}, {"bc", std::string("le")}});
    for (std::size_t m = 0; m < 4; ++m) append_map(writer, m, 0.5 * static_cast<double>(m));
  }
  const std::string script =
      "import h5py, numpy as np\n"
      "f = h5py.File('" + path.string() + "', 'r')\n"
      "assert np.allclose(f['x'][:], [1, 3, 5, 7, 9]), f['x'][:]\n"
      "assert np.allclose(f['y'][:], [0.75, 2.25, 3.75]), f['y'][:]\n"
      "assert f['t'].shape == (4,) and f['t'].maxshape == (None,)\n"
      "for k in ('sigma_xy', 'pressure'):\n"
      "    d = f[k]\n"
      "    assert d.shape == (4, 3, 5) and d.maxshape == (None, 3, 5), (k, d.shape, d.maxshape)\n"
      "    assert d.chunks == (1, 3, 5), d.chunks\n"
      "assert np.allclose(f['t'][:], [0, 0.5, 1, 1.5])\n"
      "s = f['sigma_xy'][2]\n"
      "assert abs(s[1, 4] - (2 + 0.04 + 0.0001)) < 1e-12, s\n"
      "assert abs(f['pressure'][3, 2, 0] - (1003 + 0.0002)) < 1e-12\n"
      "a = f.attrs\n"
      "assert a['phi'] == 0.8 and a['bc'] == 'le' and isinstance(a['bc'], str), dict(a)\n"
      "assert a['format'] == 'rheochaos-maps' and a['quantities'] == 'sigma_xy,pressure'\n"
      "for key in ('rheochaos_version', 'git', 'hdf5_version'):\n"
      "    assert isinstance(a[key], str) and a[key], key\n"
      "print('OK')\n";
  { std::ofstream(dir / "check.py") << script; }
  const auto result = io_test::run_shell(std::string(python) + " '" + (dir / "check.py").string() + "'", dir.path());
  EXPECT_EQ(result.exit_code, 0) << result.out;
  EXPECT_NE(result.out.find("OK"), std::string::npos) << result.out;
}

}  // namespace
}  // namespace rheochaos::io
