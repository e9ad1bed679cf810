"""The measured run as an object: RunSettings validated on creation, and a
MeasuredRun that extends and saves without any private argument."""

import numpy as np
import pytest

from granf import InputError, Mixture, dsmc

MIXTURE = Mixture.common_alpha(4, 1 / 3, 1, 0.75)


def _start(**fields):
    settings = dsmc.RunSettings(measure_time=20, **fields)
    return dsmc.MeasuredRun.start(MIXTURE, "shear", 2000, 2, seed=5, settings=settings, threads=1)


def test_an_extended_run_is_the_run_asked_for_the_longer_time():
    """Extending from 20 to 60 reduced times gives, bit for bit, the run
    asked for 60 from the start: the chunks are the same, and both stop at
    the first chunk boundary where 60 have been averaged after the transient."""
    run = _start()
    short = run.measure()
    longer = run.extend(60)
    fresh = dsmc.run(MIXTURE, "shear", 2000, 2, seed=5, measure_time=60, threads=1)
    assert short.details["counters"]["measured_reduced_time"] < 60 <= longer.details["counters"]["measured_reduced_time"]
    assert longer.values == fresh.values and longer.errors == fresh.errors
    assert longer.details["counters"]["steps"] == fresh.details["counters"]["steps"]


def test_a_saved_run_taken_up_again_continues_exactly(tmp_path):
    run = _start()
    run.measure()
    run.save(tmp_path / "run.ck")
    again = dsmc.MeasuredRun.load(tmp_path / "run.ck")
    assert again.settings == run.settings
    a, b = run.extend(40), again.extend(40)
    assert a.values == b.values and np.array_equal(run.sim.velocities, again.sim.velocities)


@pytest.mark.parametrize("field,value", [("measure_time", -1.0), ("collision_step", 1.5), ("shear_step", 0.0),
                                         ("chunk_time", float("nan")), ("initial_temperature", float("inf"))])
def test_run_settings_name_the_bad_field(field, value):
    with pytest.raises(InputError, match=field):
        dsmc.RunSettings(**{field: value})


def test_an_unknown_setting_is_refused_by_name():
    with pytest.raises(TypeError, match="measure_tme"):
        dsmc.run(MIXTURE, particles=2000, replicas=2, measure_tme=20)
    with pytest.raises(InputError, match="either"):
        dsmc.run(MIXTURE, particles=2000, settings=dsmc.RunSettings(), measure_time=20)


def test_settings_are_frozen_and_fill_the_flow_default_step():
    s = dsmc.RunSettings()
    with pytest.raises(AttributeError):
        s.measure_time = 5.0
    assert s.for_flow("shear").collision_step == 0.01 and s.for_flow("cooling").collision_step == 0.05
    assert dsmc.RunSettings(collision_step=0.02).for_flow("cooling").collision_step == 0.02


def test_the_kernel_flow_codes_have_one_name():
    assert dsmc.FLOW_CODES == {"free": 0, "shear": 1, "cooling": 2}
    assert not hasattr(dsmc, "FLOWS")


def test_progress_is_a_bool_or_a_callable_as_in_run_scene(capsys):
    """progress=True draws a bar on stderr (as run_scene's progress=True), a
    callable is called with the reduced time, and neither changes the result."""
    from granf import Mixture, dsmc
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    seen = []
    quiet = dsmc.run(m, particles=600, replicas=2, measure_time=10, seed=4)
    capsys.readouterr()
    shown = dsmc.run(m, particles=600, replicas=2, measure_time=10, seed=4, progress=True)
    assert "DSMC reduced time" in capsys.readouterr().err
    called = dsmc.run(m, particles=600, replicas=2, measure_time=10, seed=4, progress=seen.append)
    assert seen == sorted(seen) and seen[-1] >= 10
    assert quiet.values == shown.values == called.values


@pytest.mark.parametrize("flow", ["shear", "cooling"])
def test_the_series_grown_chunk_by_chunk_is_the_whole_records(flow):
    """The stepping loop reduces each chunk's new samples only (O(chunk) a
    chunk): its series, which the time series report, equal the whole
    record's reduced at once, bit for bit, through an extension too."""
    from granf.dsmc.reduced import loss_temperatures, reduced_observables
    m = Mixture(10, 1, 1, 0.75, 0.75, 0.75) if flow == "shear" else Mixture(4, 1 / 3, 1, 0.8, 0.8, 0.8)
    run = dsmc.MeasuredRun.start(m, flow, 1000, 2, 3, dsmc.RunSettings(measure_time=12, time_series=True))
    key = "T_star" if flow == "shear" else "zeta_star"
    before, r = 0, run.measure()
    for step in (0, 1):
        if step:
            r = run.extend(r.details["counters"]["measured_reduced_time"] + 15)
        rec = run.loop.record
        whole = reduced_observables(run.sim.units, rec.moments.mean(axis=0),
                                    (rec.energy / rec.intervals[None, :, None]).mean(axis=0),
                                    loss_temperatures(flow, rec.moments, rec.energy, rec.steps).mean(axis=0))
        got = np.asarray(r.details["time_series"][key])[1:]          # after the t = 0 row, the starting state
        assert rec.n > before + 40 and got.shape == (rec.n,) and np.array_equal(got, whole[key])
        before = rec.n
    run.close()
