"""Data's arrays are numpy views on the C++ storage: the same memory across steps, no new
arrays per step, read-only where writing would break the step's invariants."""
import threading
import tracemalloc

import numpy as np
import pytest

import rubsim

NUMPY_DOMAIN = 389047  # numpy's tracemalloc domain for array data (numpy/core/src/multiarray/alloc.c)


def address(a):
    return a.__array_interface__["data"][0]


def test_views_share_memory_with_data_across_steps(ball):
    d = rubsim.Data(ball)
    q, u, La, active, stats = d.q, d.u, d.La, d.active, d.step_stats
    addresses = [address(x) for x in (q, u, La, active, stats)]
    y0 = float(q[1])
    for _ in range(2000):
        rubsim.step(ball, d)
    assert d.q is q and d.u is u and d.La is La and d.active is active and d.step_stats is stats
    assert [address(x) for x in (d.q, d.u, d.La, d.active, d.step_stats)] == addresses
    assert q[1] < y0                   # the ball fell: the view shows the new state
    assert d.t == pytest.approx(0.2)
    assert q.shape == (ball.nq,) and La.shape == (ball.n_rows,)
    assert active.dtype == np.bool_ and active.shape == (len(ball.contacts),)
    assert d.run_stats.steps == 2000
    assert stats.shape == () and not stats.flags.writeable
    assert stats["status"] == 0 and stats["active_contacts"] == int(active.sum())


def test_step_stats_are_the_live_record():
    # the ball at rest on the floor from the start: the contact is active and solved every step
    m = rubsim.scenario(BALL_ON_FLOOR)
    d = rubsim.Data(m)
    stats = d.step_stats
    assert stats["iterations"] == 0
    rubsim.step(m, d)
    assert stats["active_contacts"] == 1 and stats["iterations"] >= 1   # the same view, updated
    assert stats["residual"] >= 0.0 and stats["max_penetration"] >= 0.0
    with pytest.raises(ValueError):
        stats["iterations"] = 3


BALL_ON_FLOOR = """options: {dt: 1.0e-3, t_end: 0.1, gravity: [0, -9.81, 0]}
bodies:
  - {name: ball, type: planar, mass: 1.0, inertia: 0.004, position: [0.0, 0.1]}
contacts:
  - {name: floor, type: sphere-plane, frame1: ball, frame2: ground, radius1: 0.1,
     normal: [0, 1, 0]}
"""


def test_writing_q_sets_the_state_and_solver_arrays_are_read_only(ball):
    d = rubsim.Data(ball)
    d.q[1] = 2.0                        # lift the ball: a legal state
    d.u[:] = 0.0
    rubsim.step(ball, d)
    assert d.q[1] == pytest.approx(2.0, abs=1e-6)
    for a in (d.La, d.active, d.signals):
        assert not a.flags.writeable
    with pytest.raises(ValueError):
        d.La[0] = 1.0
    with pytest.raises(ValueError):
        d.active[0] = True
    with pytest.raises(ValueError):
        d.q[:] = np.zeros(ball.nq + 1)  # wrong shape


def test_views_keep_the_data_alive(ball):
    d = rubsim.Data(ball)
    q = d.q
    for _ in range(10):
        rubsim.step(ball, d)
    expected = q.copy()
    del d
    assert np.array_equal(q, expected)  # the storage outlives the Python Data


def test_a_step_from_python_allocates_no_arrays(ball):
    d = rubsim.Data(ball)
    for _ in range(20):                 # the first steps size the workspace
        rubsim.step(ball, d)
    tracemalloc.start()
    try:
        before = tracemalloc.take_snapshot()
        for _ in range(1000):
            rubsim.step(ball, d)
            d.q, d.u, d.La, d.active    # the views: the same objects, nothing new
        after = tracemalloc.take_snapshot()
    finally:
        tracemalloc.stop()
    numpy_only = [tracemalloc.DomainFilter(True, NUMPY_DOMAIN)]
    assert sum(s.size_diff for s in after.filter_traces(numpy_only).compare_to(
        before.filter_traces(numpy_only), "filename")) == 0
    growth = sum(s.size_diff for s in after.compare_to(before, "filename"))
    assert growth < 4096, "1000 steps allocated %d bytes that stay" % growth


def test_simulate_releases_the_gil(tmp_path):
    model = rubsim.scenario(rubsim_example("disk_in_ring.yaml"), t_end=1.0)
    counter = [0]
    done = threading.Event()

    def count():
        while not done.is_set():
            counter[0] += 1

    worker = threading.Thread(target=count)
    worker.start()
    try:
        rubsim.simulate(model)
    finally:
        done.set()
        worker.join()
    # with the GIL held for the whole run the thread would run only between Python calls
    assert counter[0] > 10000, counter[0]


def rubsim_example(name):
    from conftest import example
    return example(name)


def test_ctrl_c_stops_simulate(tmp_path):
    import os
    import signal
    model = rubsim.scenario(rubsim_example("disk_in_ring.yaml"), t_end=500.0)
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        rubsim.simulate(model, output=str(tmp_path / "int.h5"))
    timer.join()
    assert rubsim.Results(tmp_path / "int.h5")["solver"].t[-1] < 500.0


def test_progress_callback(tmp_path):
    seen = []
    rubsim.simulate(rubsim.scenario(rubsim_example("bouncing_ball.yaml"), t_end=0.5),
                    progress=lambda t, t_end: seen.append((t, t_end)), progress_interval=0.0)
    assert seen and seen[-1] == (pytest.approx(0.5), 0.5)
    assert all(a[0] <= b[0] for a, b in zip(seen, seen[1:]))
