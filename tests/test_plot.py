"""plot: the six figures for one and two bags, sparse bags, the point reduction, bad bags."""
import numpy as np
import pytest

from hfv_tools import bag_io, plot, synthetic

PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def bags(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("plot")
    synthetic.write_run(tmp / "hb", 12.0, t_u=6.0)
    synthetic.write_run(tmp / "tbc", 12.0, t_u=6.0, laws={"velocity": "tbc", "altitude": "tbc"}, swap_at=9.0,
                        error_nominal=(2.0, 20.0))
    return tmp


def _check_pngs(out, paths):
    assert [p.name for p in paths] == [f"{name}.png" for name in plot.FIGURES]
    for path in paths:
        assert path.parent == out and path.stat().st_size > 10_000
        assert path.read_bytes()[:8] == PNG


@pytest.mark.parametrize("names", [["hb"], ["hb", "tbc"]])
def test_figures_written(bags, tmp_path, capsys, names):
    out = tmp_path / "figs"
    assert plot.main([str(bags / n) for n in names] + ["--out", str(out)]) == 0
    printed = capsys.readouterr().out.split()
    _check_pngs(out, [out / f"{name}.png" for name in plot.FIGURES])
    assert printed == [str(out / f"{name}.png") for name in plot.FIGURES]


def test_the_overview_has_a_panel_of_each_figure(bags, tmp_path, capsys):
    overview = tmp_path / "panel" / "overview.png"
    assert plot.main([str(bags / "hb"), str(bags / "tbc"), "--out", str(tmp_path / "figs"),
                      "--overview", str(overview)]) == 0
    assert capsys.readouterr().out.split()[-1] == str(overview)
    assert overview.read_bytes()[:8] == PNG and overview.stat().st_size > 10_000
    assert sorted(name for name, _ in plot.OVERVIEW) == sorted(plot.FIGURES)


def test_run_data(bags):
    run = plot.load_run(bags / "tbc")
    assert run["label"] == "tbc +swap" and run["t_u"] == 6.0
    assert run["swaps"] == [(9.0, "velocity: hb->tbc")]
    assert len(run["t"]) == len(run["velocity_error"]) == 1201
    assert np.max(np.abs(run["velocity_error"][run["t_ref"] <= 6.0])) == pytest.approx(2.0)
    assert np.allclose(run["throttle_phi_hat"][run["t_throttle"] > 6.0], 5.0)


def test_sparse_bag_still_plots(tmp_path):
    with bag_io.BagWriter(tmp_path / "only_states", {}) as writer:
        for k in range(50):
            writer.write("/hfv/state", k * 10_000_000, {"step": k, "velocity": 7846.0})
    paths = plot.plot_runs([plot.load_run(tmp_path / "only_states")], tmp_path / "out")
    assert all(p.stat().st_size > 0 for p in paths)


def test_reduce_points_keeps_extremes():
    t = np.linspace(0.0, 100.0, 100_001)
    y = np.sin(t)
    y[54321] = 7.0   # a single-sample spike (chattering) must survive the reduction
    tr, yr = plot.reduce_points(t, y, 1000)
    assert len(tr) <= 1000 and np.all(np.diff(tr) >= 0)
    assert yr.max() == 7.0 and yr.min() == pytest.approx(-1.0, abs=1e-6)
    assert len(plot.reduce_points(t[:10], y[:10], 1000)[0]) == 10  # short curves are left alone


def test_bad_bag_exit_2(tmp_path, capsys):
    assert plot.main([str(tmp_path / "absent"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1
    assert not (tmp_path / "o").exists()
