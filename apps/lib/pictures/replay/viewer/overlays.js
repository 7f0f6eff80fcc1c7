// What the replay lays over the scene on request: the final refinement's parameter values,
// the rejected samples coloured by why they were rejected (sample_recorder.h), and a learned
// density as a heat-map on the surface under its bounds (replay_density.h).
window.RefineryReplay = window.RefineryReplay || {};
(function (R) {
  'use strict';

  R.roleColors = { grasp: 0xd62fd6, place: 0x17a6a6, base: 0x666666 };
  R.reasonColors = {
    ik: 0xffa000, collision: 0xe02020, motion: 0x7b3fc0, precondition: 0x8c564b, replaced: 0x9a9a9a,
  };
  R.reasonNames = {
    ik: 'IK infeasible', collision: 'collision', motion: 'motion planner', precondition: 'precondition',
    replaced: 'replaced',
  };

  function markers(samples, colorOf, radius) {
    const g = new THREE.Group();
    const geometry = new THREE.SphereBufferGeometry(radius, 12, 8);
    const materials = {};
    for (const s of samples) {
      const color = colorOf(s);
      materials[color] = materials[color] || new THREE.MeshBasicMaterial({ color: color });
      const m = new THREE.Mesh(geometry, materials[color]);
      m.position.set(s.position[0], s.position[1], s.position[2]);
      m.name = s.name;
      g.add(m);
    }
    return g;
  }

  // The ramp of `plot-sampler` (density_plot.cpp): pale yellow (low) to dark red (the
  // grid's maximum), nearly opaque so that it reads on the beige table.
  const heatStops = [[255, 255, 229], [254, 227, 145], [254, 153, 41], [217, 72, 1], [127, 39, 4]];
  function heatColor(v) {
    const s = Math.min(Math.max(v, 0), 1) * 4;
    const i = Math.min(3, Math.floor(s));
    const f = s - i;
    const a = heatStops[i];
    const b = heatStops[i + 1];
    return [0, 1, 2].map((k) => Math.round(a[k] + f * (b[k] - a[k]))).concat([220]);
  }

  function heatMap(density) {
    const n0 = density.cells[0];
    const n1 = density.cells[1];
    const pixels = new Uint8Array(n0 * n1 * 4);
    for (let i = 0; i < n0; ++i) {
      for (let j = 0; j < n1; ++j) {
        const c = heatColor(density.values[i * n1 + j]);
        pixels.set(c, (j * n0 + i) * 4);  // texel (i, j): u along axis 0, v along axis 1
      }
    }
    const texture = new THREE.DataTexture(pixels, n0, n1, THREE.RGBAFormat);
    texture.magFilter = THREE.NearestFilter;
    texture.needsUpdate = true;
    const o = new THREE.Vector3().fromArray(density.origin);
    const a0 = new THREE.Vector3().fromArray(density.axis0);
    const a1 = new THREE.Vector3().fromArray(density.axis1);
    o.z += 0.004;  // over the table top and the regions on it
    const corners = [o, o.clone().add(a0), o.clone().add(a0).add(a1), o.clone().add(a1)];
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(
      [].concat(...corners.map((c) => [c.x, c.y, c.z])), 3));
    geometry.setAttribute('uv', new THREE.Float32BufferAttribute([0, 0, 1, 0, 1, 1, 0, 1], 2));
    geometry.setIndex([0, 1, 2, 0, 2, 3]);
    const mesh = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({
      map: texture, transparent: true, side: THREE.DoubleSide, depthWrite: false,
    }));
    mesh.name = 'density ' + density.type;
    return mesh;
  }

  R.makeOverlays = function (data, scene) {
    const finalValues = markers(data.samples.final, (s) => R.roleColors[s.role] || 0x333333, 0.018);
    const rejected = markers(data.samples.rejected, (s) => R.reasonColors[s.reason] || 0x000000, 0.01);
    const densities = {};
    for (const d of data.densities) {
      densities[d.type] = heatMap(d);
      densities[d.type].visible = false;
      scene.add(densities[d.type]);
    }
    rejected.visible = false;
    scene.add(finalValues, rejected);
    const counts = {};
    for (const s of data.samples.rejected) counts[s.reason] = (counts[s.reason] || 0) + 1;
    return {
      reasonCounts: counts,
      densityTypes: Object.keys(densities),
      showFinal: (on) => { finalValues.visible = on; },
      showRejected: (on) => { rejected.visible = on; },
      // null: none shown
      showDensity: (type) => {
        for (const t of Object.keys(densities)) densities[t].visible = t === type;
      },
    };
  };
})(window.RefineryReplay);
