// make-reference.mjs — writes the three.js reference cases that
// tests/core/test_conventions_reference.cpp checks core/conventions.h's
// three.js form (Tool::ThreeJs) against, from three.js itself (the version
// pinned in package.json / package-lock.json here; scripts/install-threejs).
//
//   node tools/threejs/make-reference.mjs > tests/data/conventions/threejs_reference.jsonl
//
// All in three.js's own axes and radians, for each of its six orders:
// - "to_euler": a seeded random unit quaternion (x, y, z, w) and
//   Euler.setFromQuaternion(q, order) (through Matrix4 and
//   setFromRotationMatrix, three's own path);
// - "from_euler": random angles and Quaternion.setFromEuler, with the matrix
//   Matrix4.makeRotationFromEuler gives (rows);
// - "near_lock": angles whose middle one is 1e-2, 1e-4, 1e-6 or 0 rad from
//   ±π/2, made into a quaternion by three and read back by three: within
//   about 4.5e-4 rad of the lock three sets the third angle to 0.
// The generator is seeded (mulberry32), so the output is the same on every
// run; ctest's core.threejs_reference_regenerates compares it with the
// committed file. Exit status 77 (ctest: skipped) when three is not installed.
const kSkipped = 77;

let THREE;
try {
  THREE = await import('three');
} catch (error) {
  console.log(`skipped: three is not installed next to ${import.meta.url} ` +
              `(run scripts/install-threejs): ${error.message.split('\n')[0]}`);
  process.exit(kSkipped);
}

const kOrders = ['XYZ', 'YXZ', 'ZXY', 'ZYX', 'YZX', 'XZY'];

function mulberry32(seed) {
  return () => {
    seed = (seed + 0x6D2B79F5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const random = mulberry32(20261224);
const uniform = (lo, hi) => lo + (hi - lo) * random();

// Uniform on the rotations (Shoemake, Graphics Gems III).
function randomQuaternion() {
  const u1 = random(), u2 = 2 * Math.PI * random(), u3 = 2 * Math.PI * random();
  const a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
  return new THREE.Quaternion(a * Math.sin(u2), a * Math.cos(u2), b * Math.sin(u3), b * Math.cos(u3));
}

const xyzw = (q) => [q.x, q.y, q.z, q.w];
const angles = (e) => [e.x, e.y, e.z];
function rows(m) {
  const t = m.elements;  // column-major
  return [[t[0], t[4], t[8]], [t[1], t[5], t[9]], [t[2], t[6], t[10]]];
}

const lines = [];
for (let n = 0; n < 60; ++n) {
  const q = randomQuaternion();
  for (const order of kOrders) {
    const e = new THREE.Euler().setFromQuaternion(q, order);
    lines.push({case: `random ${n}, ${order}`, kind: 'to_euler', order, quat_xyzw: xyzw(q), angles_rad: angles(e)});
  }
}
for (let n = 0; n < 60; ++n) {
  const order = kOrders[n % 6];
  const e = new THREE.Euler(uniform(-Math.PI, Math.PI), uniform(-Math.PI, Math.PI), uniform(-Math.PI, Math.PI), order);
  const q = new THREE.Quaternion().setFromEuler(e);
  const m = new THREE.Matrix4().makeRotationFromEuler(e);
  lines.push({case: `from_euler ${n}, ${order}`, kind: 'from_euler', order, angles_rad: angles(e),
              quat_xyzw: xyzw(q), matrix: rows(m)});
}
for (const order of kOrders) {
  const middle = 'XYZ'.indexOf(order[1]);
  for (const offset of [1e-2, 1e-4, 1e-6, 0]) {
    for (const lock of [Math.PI / 2, -Math.PI / 2]) {
      const given = [uniform(-3, 3), uniform(-3, 3), uniform(-3, 3)];
      given[middle] = lock - Math.sign(lock) * offset;
      const q = new THREE.Quaternion().setFromEuler(new THREE.Euler(...given, order));
      const e = new THREE.Euler().setFromQuaternion(q, order);
      lines.push({case: `near lock ${offset}, ${order}, middle ${given[middle]}`, kind: 'near_lock', order,
                  quat_xyzw: xyzw(q), angles_rad: angles(e)});
    }
  }
}
process.stdout.write(lines.map((line) => JSON.stringify(line)).join('\n') + '\n');
