// SPDX-License-Identifier: MIT
// scripts/shells.mjs: the one source of the playground pages' shared HTML shell: the head's
// preamble (charset, viewport, title, kit/kit.css, kit/served.js, the import map, the page's
// module) and the top bar (brand, crumbs, note). Each web/*.html keeps its own <style>, body
// and content; this script writes the shared parts into it from PAGES below.
//
//   node scripts/shells.mjs           rewrite every page's shell from PAGES
//   node scripts/shells.mjs --check   list the pages whose shell differs (exit 1), write nothing
//
// tests/node/shells.test.mjs runs the check, so a shell edited by hand in one page fails
// npm test: edit PAGES (or the templates) here and run the script instead.
// kit/served.js stays a classic script in every head, before any module: opened as file://
// (where modules do not load) the page still says it must be served.
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const WEB = fileURLToPath(new URL('../web/', import.meta.url));

// imports: 'inbetween' (the package), 'three' (the package and three.js) or null (no import map).
// crumbs: the top bar's path after the brand ([text, href] for a link); no topbar: the landing page.
export const PAGES = {
  index: { title: 'inbetween playground', module: null, imports: null, topbar: null },
  figures: { title: 'Figures', module: 'figures.js', imports: null, topbar: { crumbs: ['Figures'], note: 'every figure of the chapter, live' } },
  figview: { title: 'Figure views', module: 'figview.js', imports: 'inbetween', topbar: { crumbs: [['Figures', 'figures.html'], 'Views'], note: 'small views for the chapter\'s diagrams, drawn by the library' } },
  curves: { title: 'Curves', module: 'curves.js', imports: 'inbetween', topbar: { crumbs: ['Curves'], note: 'interpolating and approximating splines, continuity, arc length' } },
  speed: { title: 'Speed', module: 'speed/main.js', imports: 'inbetween', topbar: { crumbs: ['Speed'], note: 'distance-time functions: ease-in/ease-out, velocity curves, motion along a path' } },
  orientation: { title: 'Orientation', module: 'orientation.js', imports: 'three', topbar: { crumbs: ['Orientation'], note: 'Euler angles, slerp, Bezier quaternion curves and squad through key orientations' } },
  camera: { title: 'Camera path', module: 'camera.js', imports: 'three', topbar: { crumbs: ['Camera path'], note: 'Frenet, rotation-minimizing and center-of-interest frames along a 3D path' } },
  smoothing: { title: 'Smoothing', module: 'smoothing.js', imports: 'inbetween', topbar: { crumbs: ['Smoothing'], note: 'linear, cubic and convolution smoothing of noisy paths and signals' } },
  surface: { title: 'Paths on surfaces', module: 'surface.js', imports: 'three', topbar: { crumbs: ['Paths on surfaces'], note: 'A plane cut between two points and a downhill path on a terrain (Figs. 74-75)' } },
  shapes: { title: 'Shapes', module: 'shapes.js', imports: 'inbetween', topbar: { crumbs: ['Shapes'], note: 'key-frame shape interpolation: vertex correspondence, in-betweens, moving point constraints' } },
  deform2d: { title: 'Deform 2D', module: 'deform2d.js', imports: 'inbetween', topbar: { crumbs: ['Deform 2D'], note: 'grid and polyline deformation of a drawn figure' } },
  deform3d: { title: 'Deform 3D', module: 'deform3d.js', imports: 'three', topbar: { crumbs: ['Deform 3D'], note: 'Barr\'s taper, twist and bend, then a free-form deformation lattice you can drag' } },
  morph: { title: 'Morph', module: 'morph.js', imports: 'inbetween', topbar: { crumbs: ['Morph'], note: 'Feature-line and mesh morphing of two images, warps and cross-dissolve' } },
  shape3d: { title: 'Shape 3D', module: 'shape3d.js', imports: 'three', topbar: { crumbs: ['Shape 3D'], note: 'Morphing objects of different topology: star-shaped rays, axial slices, sphere mapping' } },
};

const IMPORT_MAPS = {
  inbetween: ['  <script type="importmap">', '    { "imports": { "inbetween": "/wasm/js/index.js" } }', '  </script>'],
  three: ['  <script type="importmap">', '    { "imports": {', '      "inbetween": "/wasm/js/index.js",',
    '      "three": "/node_modules/three/build/three.module.js"', '    } }', '  </script>'],
};

// The head's shared lines, from <!doctype html> to the page's module script.
export function renderHead(p) {
  return [
    '<!doctype html>',
    '<html lang="en">',
    '<head>',
    '  <meta charset="utf-8">',
    '  <meta name="viewport" content="width=device-width, initial-scale=1">',
    `  <title>${p.title === PAGES.index.title ? p.title : `${p.title} · inbetween playground`}</title>`,
    '  <link rel="stylesheet" href="kit/kit.css">',
    '  <script src="kit/served.js"></script>',
    ...(p.imports ? IMPORT_MAPS[p.imports] : []),
    ...(p.module ? [`  <script type="module" src="${p.module}"></script>`] : []),
  ].join('\n') + '\n';
}

export function renderTopbar(p) {
  if (!p.topbar) return '';
  const crumb = (c) => (Array.isArray(c)
    ? `    <span class="crumb"><a href="${c[1]}">${c[0]}</a></span>`
    : `    <span class="crumb">${c}</span>`);
  return [
    '  <header class="topbar">',
    '    <a class="brand" href="index.html">in<span>between</span></a>',
    ...p.topbar.crumbs.map(crumb),
    '    <span class="spacer"></span>',
    `    <span class="note">${p.topbar.note}</span>`,
    '  </header>',
  ].join('\n') + '\n';
}

// The lines of a head that the shell owns (wherever a hand edit put them).
const OWNED = [
  /^<!doctype html>$/i, /^<html\b/, /^<head>$/, /^\s*<meta charset=/, /^\s*<meta name="viewport"/, /^\s*<title>/,
  /^\s*<link rel="stylesheet" href="kit\/kit\.css">/, /^\s*<script src="kit\/served\.js"><\/script>/,
  /^\s*<script type="module" src="[^"]*"><\/script>/,
];
const TOPBAR = /^ {2}<header class="topbar">\n[\s\S]*?<\/header>\n/m;

// The page's text with its shell rendered from p: the owned head lines and the import map
// removed from <head> (the rest, such as the page's <style>, kept in order after the shell),
// the top bar replaced.
export function withShell(text, p) {
  const end = text.indexOf('</head>');
  if (end < 0) throw new Error('no </head>');
  const head = text.slice(0, end).replace(/^\s*<script type="importmap">[\s\S]*?<\/script>\n/m, '');
  const own = head.split('\n').filter((line) => line !== '' && !OWNED.some((re) => re.test(line)));
  let out = renderHead(p) + own.map((l) => `${l}\n`).join('') + text.slice(end);
  if (p.topbar) {
    if (!TOPBAR.test(out)) throw new Error('no <header class="topbar"> to replace');
    out = out.replace(TOPBAR, renderTopbar(p));
  }
  return out;
}

export const pageFile = (name) => `${WEB}${name}.html`;

export function checkShells() {
  const wrong = [];
  for (const [name, p] of Object.entries(PAGES)) {
    const text = readFileSync(pageFile(name), 'utf8');
    if (withShell(text, p) !== text) wrong.push(`web/${name}.html`);
  }
  return wrong;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  if (process.argv.includes('--check')) {
    const wrong = checkShells();
    if (wrong.length) {
      console.error(`shells: not as scripts/shells.mjs renders them: ${wrong.join(', ')} (run node scripts/shells.mjs)`);
      process.exit(1);
    }
    console.log(`shells: all ${Object.keys(PAGES).length} pages as rendered`);
  } else {
    for (const [name, p] of Object.entries(PAGES)) {
      const file = pageFile(name);
      const text = readFileSync(file, 'utf8');
      const out = withShell(text, p);
      if (out !== text) {
        writeFileSync(file, out);
        console.log(`shells: wrote web/${name}.html`);
      }
    }
  }
}
