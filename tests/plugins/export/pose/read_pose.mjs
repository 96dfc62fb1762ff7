// Reads a .pose file with the npm `pose-format` reader (Pose.from) and prints what it read as
// JSON: the header (version, size, components with their points, limbs and colours) and the body
// (fps, frame count, every frame's points of the first person as [X, Y, Z, C]).
// Usage: node read_pose.mjs <node_modules folder> <file.pose>
import { readFileSync } from 'node:fs';
import { register } from 'node:module';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

// The package's ES modules import "./parser" without an extension, which bundlers resolve and
// Node does not: retry such a relative import with ".js".
register('data:text/javascript,' + encodeURIComponent(`
export async function resolve(specifier, context, next) {
  try {
    return await next(specifier, context);
  } catch (error) {
    if (error.code === 'ERR_MODULE_NOT_FOUND' && specifier.startsWith('.') &&
        !specifier.endsWith('.js'))
      return next(specifier + '.js', context);
    throw error;
  }
}`));

const [modules, file] = process.argv.slice(2);
const { Pose } = await import(pathToFileURL(join(modules, 'pose-format', 'dist', 'index.js')).href);
const pose = Pose.from(readFileSync(file));
const header = pose.header;
const body = pose.body;
const frames = [];
for (let i = 0; i < body.frames.length; ++i) {
  const person = body.frames[i].people[0];
  const frame = {};
  for (const component of header.components)
    frame[component.name] = person[component.name].map((p) => [p.X, p.Y, p.Z, p.C]);
  frames.push(frame);
}
process.stdout.write(JSON.stringify({
  header: {
    version: header.version,
    width: header.width,
    height: header.height,
    depth: header.depth,
    components: header.components.map((c) => ({
      name: c.name, format: c.format, points: c.points, limbs: c.limbs.map((l) => [l.from, l.to]),
      colors: c.colors.map((c) => [c.R, c.G, c.B]),
    })),
  },
  body: { fps: body.fps, frames: body._frames, people: body._people, data: frames },
}));
