"""evaluate_many releases the GIL: Python threads run while it evaluates."""

import threading
import time

import grasp


def test_python_thread_runs_during_evaluate_many(box_path, box_contacts):
    mesh = grasp.Mesh.load(box_path)
    grasps = [box_contacts] * 40
    ticks = []
    done = threading.Event()

    def ticker():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=ticker)
    thread.start()
    time.sleep(0.01)
    start = time.perf_counter()
    results = grasp.evaluate_many(mesh, grasps, edges=8, threads=1)
    end = time.perf_counter()
    done.set()
    thread.join()
    # the ticker kept ticking while the batch ran (it could not hold the GIL otherwise)
    during = [t for t in ticks if start < t < end]
    assert end - start > 0.05
    assert len(during) >= 10, (len(during), end - start)
    assert len({r.min_radius_exact for r in results}) == 1


def test_two_threads_evaluate_in_parallel(box_path, box_contacts):
    mesh = grasp.Mesh.load(box_path)
    grasps = [box_contacts] * 10
    expected = [r.as_dict() for r in grasp.evaluate_many(mesh, grasps, threads=1)]
    out = [None, None]
    inside = []

    def work(i, gravity):
        inside.append(i)
        out[i] = grasp.evaluate_many(mesh, grasps, threads=1, gravity=gravity)

    threads = [threading.Thread(target=work, args=(i, g))
               for i, g in enumerate([(0, 0, 0), (0, 0, -0.1)])]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [r.as_dict() for r in out[0]] == expected
    assert out[1][0].min_radius_exact < out[0][0].min_radius_exact
    assert sorted(inside) == [0, 1]


def test_ctrl_c_stops_plan():
    import _thread

    from conftest import DATA
    mesh = grasp.Mesh.load(DATA / "can.obj")
    timer = threading.Timer(0.3, _thread.interrupt_main)
    timer.start()
    start = time.perf_counter()
    try:
        # 400,000 draws would take minutes
        grasp.plan(mesh, "panda", samples=400000, top=3, threads=1)
        raise AssertionError("plan was not interrupted")
    except KeyboardInterrupt:
        pass
    finally:
        timer.cancel()
    assert time.perf_counter() - start < 20


def test_short_batch_finishes_during_long_batch(box_path, box_contacts):
    # with the GIL held by the long batch, the short one could only finish after it
    mesh = grasp.Mesh.load(box_path)
    finished = []
    started = threading.Event()

    def long_batch():
        started.set()
        grasp.evaluate_many(mesh, [box_contacts] * 80, threads=1)
        finished.append("long")

    def short_batch():
        grasp.evaluate_many(mesh, [box_contacts] * 2, threads=1)
        finished.append("short")

    first = threading.Thread(target=long_batch)
    first.start()
    started.wait()
    time.sleep(0.02)
    second = threading.Thread(target=short_batch)
    second.start()
    first.join()
    second.join()
    assert finished == ["short", "long"]
