// The replay's 3-D world, built once from the page's data (replay_data.h): the scene's
// bodies and regions, the robot's links, the meshes decoded from their base64 buffers.
// Poses are [x, y, z, qx, qy, qz, qw]; the world's z axis points up, as in Refinery.
window.RefineryReplay = window.RefineryReplay || {};
(function (R) {
  'use strict';

  R.colors = {
    table: 0xd9c7a0, target: 0xffb000, obstruction: 0x5b8fd0, fixed: 0x444444,
    robot: 0xdfe3e8, robotCollision: 0xb6bcc6,
  };

  function bytesOf(base64) {
    const text = atob(base64);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    return bytes.buffer;
  }
  R.float32s = (base64) => new Float32Array(bytesOf(base64));
  R.uint32s = (base64) => new Uint32Array(bytesOf(base64));

  R.setPose = function (object, poses, at) {
    const o = at || 0;
    object.position.set(poses[o], poses[o + 1], poses[o + 2]);
    object.quaternion.set(poses[o + 3], poses[o + 4], poses[o + 5], poses[o + 6]);
  };

  function material(color, opacity) {
    return new THREE.MeshLambertMaterial({
      color: color, transparent: opacity < 1, opacity: opacity,
    });
  }

  function meshGeometry(mesh) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(R.float32s(mesh.positions), 3));
    geometry.setIndex(new THREE.BufferAttribute(R.uint32s(mesh.indices), 1));
    geometry.computeVertexNormals();
    return geometry;
  }

  function shapeObject(shape, fallback, geometries) {
    let geometry;
    switch (shape.type) {
      case 'box': geometry = new THREE.BoxBufferGeometry(shape.size[0], shape.size[1], shape.size[2]); break;
      case 'sphere': geometry = new THREE.SphereBufferGeometry(shape.radius, 24, 16); break;
      case 'cylinder':
        geometry = new THREE.CylinderBufferGeometry(shape.radius, shape.radius, shape.length, 32);
        geometry.rotateX(Math.PI / 2);  // three.js cylinders stand on y, URDF ones on z
        break;
      case 'mesh': geometry = geometries[shape.mesh]; break;
      default: throw new Error('replay data: unknown shape type "' + shape.type + '"');
    }
    const c = shape.color;
    const object = new THREE.Mesh(geometry, c ? material(new THREE.Color(c[0], c[1], c[2]), c[3]) : fallback);
    R.setPose(object, shape.origin);
    return object;
  }

  function group(shapes, fallback, geometries, name) {
    const g = new THREE.Group();
    g.name = name;
    for (const s of shapes) g.add(shapeObject(s, fallback, geometries));
    return g;
  }

  function regionObject(region) {
    const c = region.color;
    const stash = region.kind !== 'goal';
    const m = new THREE.MeshBasicMaterial({
      color: new THREE.Color(c[0], c[1], c[2]), transparent: true,
      opacity: stash ? 0.35 : Math.min(1, c[3]), side: THREE.DoubleSide,
    });
    const mesh = new THREE.Mesh(new THREE.PlaneBufferGeometry(region.size[0], region.size[1]), m);
    R.setPose(mesh, region.pose);
    mesh.position.z += 0.002;  // just above the table top it lies on
    mesh.name = region.name;
    return mesh;
  }

  // Returns {bodies: name -> Group, links: [Group] (in the frames' link order), regions}.
  R.buildWorld = function (data, scene) {
    const geometries = data.meshes.map(meshGeometry);
    const world = { bodies: {}, links: [], regions: {} };
    for (const body of data.scene.bodies) {
      const g = group(body.shapes, material(R.colors[body.role] || 0x888888, 1), geometries, body.name);
      R.setPose(g, body.pose);
      scene.add(g);
      world.bodies[body.name] = g;
    }
    for (const region of data.scene.regions) {
      const mesh = regionObject(region);
      scene.add(mesh);
      world.regions[region.name] = region;
    }
    const visual = material(R.colors.robot, 1);
    const collision = material(R.colors.robotCollision, 1);
    for (const link of data.robot.links) {
      const g = group(link.shapes, link.visual ? visual : collision, geometries, link.name);
      scene.add(g);
      world.links.push(g);
    }
    return world;
  };
})(window.RefineryReplay);
