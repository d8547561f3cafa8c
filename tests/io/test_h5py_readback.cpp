// Files written by the library must be readable by h5py (Debian's python3-h5py).
#include <gtest/gtest.h>

#include <vector>

#include "io_test_support.hpp"
#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/io/hdf5_field_writer.hpp"

namespace rheochaos::io {
namespace {

const char* python = "/usr/bin/python3";

bool have_h5py(const io_test::TempDir& dir) {
  return io_test::run_shell(std::string(python) + " -c 'import h5py, numpy'", dir.path()).exit_code == 0;
}

TEST(H5pyReadback, FieldFileHasTheDocumentedLayout) {
  io_test::TempDir dir("h5py");
  if (!have_h5py(dir)) GTEST_SKIP() << "h5py not available for " << python;
  const auto path = dir / "fields.h5";
  const std::vector<double> y{0.0, 0.5, 1.0};
  {
    Hdf5FieldWriter writer(path, y, {{"phi", 0.7975}, {"points", std::int64_t{3}}, {"bc", std::string("walls")}});
    for (int r = 0; r < 4; ++r) {
      const double t = 0.25 * r;
      std::vector<double> s{t, t + 1, t + 2}, w{-t, 0.0, t}, g{1.0, 2.0, 3.0 + r};
      writer.append(t, s, w, g);
    }
  }
  const std::string script =
      "import h5py, numpy as np\n"
      "f = h5py.File('" + path.string() + "', 'r')\n"
      "assert f['y'].shape == (3,), f['y'].shape\n"
      "assert f['t'].shape == (4,) and f['t'].maxshape == (None,)\n"
      "for k in ('sigma', 'w', 'gdot'):\n"
      "    assert f[k].shape == (4, 3) and f[k].maxshape == (None, 3), (k, f[k].shape)\n"
      "    assert f[k].chunks is not None\n"
      "assert np.allclose(f['t'][:], [0, 0.25, 0.5, 0.75])\n"
      "assert np.allclose(f['sigma'][2], [0.5, 1.5, 2.5])\n"
      "assert np.allclose(f['gdot'][:, 2], [3, 4, 5, 6])\n"
      "a = f.attrs\n"
      "assert a['phi'] == 0.7975 and a['points'] == 3, dict(a)\n"
      "assert a['bc'] == 'walls' and isinstance(a['bc'], str), repr(a['bc'])\n"
      "assert a['format'] == 'rheochaos-fields'\n"
      "for key in ('rheochaos_version', 'git', 'hdf5_version', 'sundials_version', 'fftw_version'):\n"
      "    assert isinstance(a[key], str) and a[key], key\n"
      "print('OK')\n";
  { std::ofstream(dir / "check.py") << script; }
  const auto result = io_test::run_shell(std::string(python) + " '" + (dir / "check.py").string() + "'", dir.path());
  EXPECT_EQ(result.exit_code, 0) << result.out;
  EXPECT_NE(result.out.find("OK"), std::string::npos) << result.out;
}

TEST(H5pyReadback, CheckpointIsReadable) {
  io_test::TempDir dir("h5py-ckpt");
  if (!have_h5py(dir)) GTEST_SKIP() << "h5py not available for " << python;
  const auto path = dir / "checkpoint.h5";
  Checkpoint c;
  c.t = 3.5;
  c.state = {1.0, 2.0, 3.0};
  c.parameters = {{"phi", "0.7975"}, {"sigma", "0.1"}};
  c.run = {{"steps", std::int64_t{77}}};
  save_checkpoint(path, c);
  const std::string script =
      "import h5py, numpy as np\n"
      "f = h5py.File('" + path.string() + "', 'r')\n"
      "assert f.attrs['format'] == 'rheochaos-checkpoint' and f.attrs['t'] == 3.5\n"
      "assert np.array_equal(f['state'][:], [1, 2, 3])\n"
      "assert f['parameters'].attrs['sigma'] == '0.1'\n"
      "assert f['run'].attrs['steps'] == 77\n"
      "assert len(f.attrs['parameter_fingerprint']) == 16\n"
      "print('OK')\n";
  { std::ofstream(dir / "check.py") << script; }
  const auto result = io_test::run_shell(std::string(python) + " '" + (dir / "check.py").string() + "'", dir.path());
  EXPECT_EQ(result.exit_code, 0) << result.out;
  EXPECT_NE(result.out.find("OK"), std::string::npos) << result.out;
}

}  // namespace
}  // namespace rheochaos::io
