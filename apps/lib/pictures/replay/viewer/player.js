// Time in the replay: the frames the C++ side computed (replay_motion.h) and the
// interpolation between two of them (positions linearly, orientations by slerp).
window.RefineryReplay = window.RefineryReplay || {};
(function (R) {
  'use strict';

  R.makePlayer = function (data, world) {
    const times = R.float32s(data.frames.times);
    const linkPoses = R.float32s(data.frames.link_poses);
    const objectPoses = R.float32s(data.frames.object_poses);
    const objects = data.frames.objects.map((name) => world.bodies[name]);
    const count = times.length;
    if (count === 0) throw new Error('replay data: no frames');
    if (linkPoses.length !== count * world.links.length * 7 ||
        objectPoses.length !== count * objects.length * 7)
      throw new Error('replay data: frame buffers do not match ' + count + ' frames');
    const duration = times[count - 1];
    const qa = new THREE.Quaternion();
    const qb = new THREE.Quaternion();
    let current = 0;

    // The last frame at or before t.
    function frameAt(t) {
      let lo = 0;
      let hi = count - 1;
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if (times[mid] <= t) lo = mid; else hi = mid - 1;
      }
      return lo;
    }

    function place(items, poses, a, b, f) {
      const n = items.length;
      for (let k = 0; k < n; ++k) {
        const pa = (a * n + k) * 7;
        const pb = (b * n + k) * 7;
        const item = items[k];
        item.position.set(
          poses[pa] + f * (poses[pb] - poses[pa]),
          poses[pa + 1] + f * (poses[pb + 1] - poses[pa + 1]),
          poses[pa + 2] + f * (poses[pb + 2] - poses[pa + 2]));
        qa.set(poses[pa + 3], poses[pa + 4], poses[pa + 5], poses[pa + 6]);
        qb.set(poses[pb + 3], poses[pb + 4], poses[pb + 5], poses[pb + 6]);
        THREE.Quaternion.slerp(qa, qb, item.quaternion, f);
      }
    }

    function setTime(t) {
      current = Math.min(Math.max(t, 0), duration);
      const a = frameAt(current);
      const b = Math.min(a + 1, count - 1);
      const span = times[b] - times[a];
      const f = span > 0 ? Math.min(1, (current - times[a]) / span) : 0;
      place(world.links, linkPoses, a, b, f);
      place(objects, objectPoses, a, b, f);
    }

    // The plan step running at t (-1 before the first); the last one at the end.
    function stepAt(t) {
      let index = -1;
      for (let i = 0; i < data.steps.length; ++i) {
        if (data.steps[i].start <= t + 1e-9) index = i;
      }
      return index;
    }

    setTime(0);
    return {
      duration: duration,
      frames: count,
      steps: data.steps,
      setTime: setTime,
      time: () => current,
      stepAt: stepAt,
    };
  };
})(window.RefineryReplay);
