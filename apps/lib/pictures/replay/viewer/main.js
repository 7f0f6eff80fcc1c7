// Starts the replay: renderer, camera and orbit controls, the world, the player, the
// overlays and the controls; draws on demand and while playing. After every draw it
// publishes a read-only status on <body> for scripts and tests (docs/viewer.md):
// data-ready, data-time, data-step, data-objects (world positions), data-on-goal (the goal
// region under each goal object) and data-screen (where goal regions and objects are drawn,
// in CSS pixels of the page).
(function (R) {
  'use strict';

  function fail(error) {
    const box = document.getElementById('error');
    box.hidden = false;
    box.textContent = 'The replay cannot be shown: ' + (error && error.message ? error.message : error);
    document.body.dataset.ready = 'error';
    console.error(error);
  }

  function regionUnder(region, p) {
    const q = new THREE.Quaternion(region.pose[3], region.pose[4], region.pose[5], region.pose[6]);
    const local = new THREE.Vector3(p.x - region.pose[0], p.y - region.pose[1], 0)
      .applyQuaternion(q.inverse());
    return Math.abs(local.x) <= region.size[0] / 2 && Math.abs(local.y) <= region.size[1] / 2 &&
      p.z >= region.pose[2] - 0.01;
  }

  function start() {
    const data = JSON.parse(document.getElementById('replay-data').textContent);
    const container = document.getElementById('view');
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    container.appendChild(renderer.domElement);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xf4f4f0);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 0.75));
    const sun = new THREE.DirectionalLight(0xffffff, 0.55);
    sun.position.set(-2, -3, 5);
    scene.add(sun);
    const grid = new THREE.GridHelper(20, 40, 0xbbbbbb, 0xdddddd);
    grid.rotateX(Math.PI / 2);  // onto the floor (z = 0)
    scene.add(grid);

    const world = R.buildWorld(data, scene);
    const view = { player: R.makePlayer(data, world), overlays: R.makeOverlays(data, scene) };

    // The camera looks at the scene's middle from high above the far side of the tables (a
    // robot at the origin faces +x, towards them), so that the robot never hides a table
    // top and what is put on it.
    const box = new THREE.Box3();
    for (const name of Object.keys(world.bodies)) box.expandByObject(world.bodies[name]);
    for (const link of world.links) box.expandByObject(link);
    const centre = box.getCenter(new THREE.Vector3());
    const size = Math.max(box.getSize(new THREE.Vector3()).length(), 1);
    const camera = new THREE.PerspectiveCamera(40, 1, 0.02, 200);
    camera.up.set(0, 0, 1);
    camera.position.copy(centre).add(new THREE.Vector3(0.6, -0.5, 0.9).multiplyScalar(size));
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(centre);
    controls.screenSpacePanning = true;
    controls.update();

    function screenOf(v) {
      const p = v.clone().project(camera);
      const rect = renderer.domElement.getBoundingClientRect();
      return [rect.left + (p.x + 1) / 2 * rect.width, rect.top + (1 - p.y) / 2 * rect.height];
    }

    function publish() {
      const objects = {};
      const onGoal = {};
      const screen = { regions: {}, objects: {} };
      for (const name of data.frames.objects) {
        const p = world.bodies[name].position;
        objects[name] = [p.x, p.y, p.z].map((v) => Number(v.toFixed(4)));
        screen.objects[name] = screenOf(p);
      }
      for (const name of data.goal.objects) {
        const p = world.bodies[name] && world.bodies[name].position;
        onGoal[name] = (p && data.goal.regions.find((r) => world.regions[r] && regionUnder(world.regions[r], p))) || '';
      }
      for (const name of Object.keys(world.regions)) {
        const r = world.regions[name];
        const q = new THREE.Quaternion(r.pose[3], r.pose[4], r.pose[5], r.pose[6]);
        screen.regions[name] = [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([sx, sy]) => screenOf(
          new THREE.Vector3(sx * r.size[0] / 2, sy * r.size[1] / 2, 0).applyQuaternion(q)
            .add(new THREE.Vector3(r.pose[0], r.pose[1], r.pose[2]))));
      }
      const b = document.body.dataset;
      b.time = view.player.time().toFixed(3);
      b.duration = view.player.duration.toFixed(3);
      b.step = String(view.player.stepAt(view.player.time()));
      b.objects = JSON.stringify(objects);
      b.onGoal = JSON.stringify(onGoal);
      b.screen = JSON.stringify(screen);
    }

    view.render = function () {
      renderer.render(scene, camera);
      publish();
    };
    function resize() {
      const w = container.clientWidth;
      const h = Math.max(container.clientHeight, 1);
      renderer.setSize(w, h);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      view.render();
    }
    controls.addEventListener('change', view.render);
    window.addEventListener('resize', resize);
    R.wireControls(data, view);
    resize();

    let last = null;
    function tick(now) {
      if (view.playing && last !== null) {
        const t = view.player.time() + (now - last) / 1000 * view.speed();
        view.seek(Math.min(t, view.player.duration));
        if (t >= view.player.duration) view.setPlaying(false);
      }
      last = now;
      requestAnimationFrame(tick);
    }
    requestAnimationFrame(tick);
    R.view = view;  // for the console
    document.body.dataset.ready = '1';
  }

  try {
    if (typeof THREE === 'undefined' || typeof THREE.OrbitControls === 'undefined')
      throw new Error('three.js is missing from the page');
    start();
  } catch (error) {
    fail(error);
  }
})(window.RefineryReplay);
