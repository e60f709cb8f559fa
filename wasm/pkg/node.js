// The package under Node: the module instantiated at import from the .wasm beside it, so that
// `import { RobotModel } from 'spatial-wasm'` is ready to use (calling `init()` or `initSync()`
// again does nothing). Browsers and bundlers get spatial_wasm.js itself and call `init()`.
import { readFileSync } from 'node:fs';
import { initSync } from './spatial_wasm.js';

initSync({ module: readFileSync(new URL('./spatial_wasm_bg.wasm', import.meta.url)) });

export * from './spatial_wasm.js';
export { default } from './spatial_wasm.js';
