# SPDX-License-Identifier: MIT
# The collision world against exact answers, its batch form, and two threads at once.
import pathlib
import threading
import time

import numpy as np
import pytest

import cspace

BOX = cspace.CollisionRobot.box(1, 0.5)


@pytest.fixture(scope="module")
def env1(data: pathlib.Path) -> cspace.Scene:
    return cspace.read_scene_file(str(data / "env1.scene"))  # rect A 3 3 1 4, rect B 6 5 3 2


def exact_contact(scene: cspace.Scene, x: str, y: str) -> cspace.Contact:
    # The 1 x 0.5 box at (x, y), heading 0, exactly, against obstacle A.
    body = cspace.make_rectangle(cspace.Decimal(x) - "0.5", cspace.Decimal(y) - "0.25", 1, "0.5")
    return cspace.relate(cspace.Region(body), cspace.Region(scene.obstacles[0].shape)).contact


def test_overlapping_and_free_agree_with_the_exact_answer(env1):
    world = cspace.CollisionWorld(env1)
    hit = world.collides(BOX, (3.2, 5, 0))
    assert exact_contact(env1, "3.2", "5") == cspace.Contact.overlapping
    assert hit and hit.what == "A" and hit.obstacle == 0
    assert exact_contact(env1, "2", "5") == cspace.Contact.disjoint
    assert not world.collides(BOX, cspace.Pose2(2, 5, 0))
    assert world.clearance(BOX, (2, 5, 0)).distance == pytest.approx(0.5, abs=1e-9)  # 3 - (2 + 0.5)
    assert world.collides(BOX, (0.2, 5, 0)).what == "bounds"


def test_touching_has_zero_clearance(env1):
    world = cspace.CollisionWorld(env1)
    assert exact_contact(env1, "2.5", "5") == cspace.Contact.touching  # the box's right edge on A's left
    assert world.clearance(BOX, (2.5, 5, 0)).distance == 0.0
    assert world.clearance(BOX, (2.4999, 5, 0)).distance == pytest.approx(1e-4, abs=1e-9)


def test_batch_equals_the_loop(data: pathlib.Path):
    world = cspace.CollisionWorld(cspace.read_scene_file(str(data / "env2.scene")))
    rng = np.random.default_rng(17)
    poses = rng.uniform([0, 0, -np.pi], [10, 10, np.pi], (2000, 3))
    batch = world.collides(BOX, poses)
    assert batch.dtype == np.bool_ and batch.shape == (2000,)
    loop = np.array([world.collides(BOX, cspace.Pose2(*p)).colliding for p in poses])
    np.testing.assert_array_equal(batch, loop)
    assert 100 < batch.sum() < 1900
    np.testing.assert_array_equal(world.collides(BOX, poses.tolist()), batch)  # lists convert too
    assert world.collides(BOX, np.empty((0, 3))).shape == (0,)
    with pytest.raises(cspace.InvalidArgument):
        world.collides(BOX, np.zeros((4, 2)))


def test_points_and_motions(env1):
    world = cspace.CollisionWorld(env1)
    assert world.collides((3, 5)).what == "A"  # on A's boundary: a point robot touches it
    assert not world.collides((2.999, 5))
    through = world.motion_valid((1, 5), (5, 5), cspace.MotionCheck.certified)
    assert not through.valid and 0 < through.last_valid < 1 and through.hit.what == "A"
    assert world.motion_valid(BOX, (1, 1, 0), (1, 9, 1.5), "certified").valid


def test_two_threads_check_separate_worlds_at_once(data: pathlib.Path):
    worlds = [cspace.CollisionWorld(cspace.read_scene_file(str(data / n))) for n in ("env1.scene", "env2.scene")]
    rng = np.random.default_rng(5)
    sample = rng.uniform([0, 0, -np.pi], [10, 10, np.pi], (50_000, 3))
    t0 = time.perf_counter()
    worlds[0].collides(BOX, sample)
    rate = len(sample) / (time.perf_counter() - t0)
    n = min(int(rate * 0.5) + 1, 8_000_000)  # enough poses for calls of about 0.5 s on this machine
    poses = rng.uniform([0, 0, -np.pi], [10, 10, np.pi], (n, 3))
    expected = [w.collides(BOX, poses) for w in worlds]
    results, spans = [None, None], [None, None]

    def work(i):
        t0 = time.perf_counter()
        results[i] = worlds[i].collides(BOX, poses)
        spans[i] = (t0, time.perf_counter())

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    ticks = []
    for t in threads:
        t.start()
    while any(t.is_alive() for t in threads):
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    for t in threads:
        t.join()
    for got, want in zip(results, expected):
        np.testing.assert_array_equal(got, want)
    # Had a call kept the GIL, this thread could not have run in the middle third of it.
    for t0, t1 in spans:
        third = (t1 - t0) / 3
        assert any(t0 + third < t < t1 - third for t in ticks), (spans, len(ticks))
    assert spans[0][0] < spans[1][1] and spans[1][0] < spans[0][1]  # the two calls overlapped


def test_poses_that_are_not_finite_and_bad_outlines_are_refused(env1):
    world = cspace.CollisionWorld(env1)
    for pose in ((float("nan"), 5, 0), (2, 5, float("inf"))):
        with pytest.raises(cspace.InvalidArgument, match="not finite"):
            world.collides(BOX, pose)
        with pytest.raises(cspace.InvalidArgument, match="not finite"):
            world.clearance(BOX, pose)
    with pytest.raises(cspace.InvalidArgument):
        world.collides(BOX, np.array([[2, 5, 0], [float("nan"), 5, 0]]))
    with pytest.raises(cspace.InvalidArgument):
        cspace.CollisionRobot.rigid(cspace.Robot("x", cspace.Polygon([(0, 0), (0, 0), (1, 0), (1, 1)])))
