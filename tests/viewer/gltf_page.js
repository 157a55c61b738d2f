// Bundled by browser_test.js into a blank page: three.js's GLTFLoader loads a .glb and its
// animation is sampled, as a three.js application would play it.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

let gltf = null;
let mixer = null;

window.loadGltf = async (base64) => {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  gltf = await new GLTFLoader().parseAsync(bytes.buffer, '');
  mixer = new THREE.AnimationMixer(gltf.scene);
  for (const clip of gltf.animations) {
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
  return { animations: gltf.animations.length, duration: gltf.animations.length ? gltf.animations[0].duration : 0 };
};

// A node's place at `time` seconds of animation, back in rubicon's frame (Z up; glTF is Y up),
// and whether it is shown (rubicon export hides a body by scaling it to nothing).
window.gltfAt = (name, time) => {
  mixer.setTime(time);
  gltf.scene.updateMatrixWorld(true);
  const node = gltf.scene.getObjectByName(THREE.PropertyBinding.sanitizeNodeName(name));
  if (!node) throw new Error(`the glTF has no node '${name}'`);
  const p = node.getWorldPosition(new THREE.Vector3());
  // Its own scale (the root node only turns the scene): a matrix scaled to nothing does not
  // decompose back into its scale.
  return { position: [p.x, -p.z, p.y], visible: Math.abs(node.scale.x) > 1e-6 };
};
