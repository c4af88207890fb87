// Typeset TeX strings with a real MathJax (mathjax-full, TeX input with every package,
// the noerrors/noundefined packages left out so that errors are errors) and report the
// first error of each.  stdin: a JSON list of TeX strings (math-mode content, display);
// stdout: a JSON list of null (rendered) or the error message.
const {mathjax} = require('mathjax-full/js/mathjax.js');
const {TeX} = require('mathjax-full/js/input/tex.js');
const {SVG} = require('mathjax-full/js/output/svg.js');
const {liteAdaptor} = require('mathjax-full/js/adaptors/liteAdaptor.js');
const {RegisterHTMLHandler} = require('mathjax-full/js/handlers/html.js');
const {AllPackages} = require('mathjax-full/js/input/tex/AllPackages.js');

const adaptor = liteAdaptor();
RegisterHTMLHandler(adaptor);
const packages = AllPackages.filter((p) => p !== 'noerrors' && p !== 'noundefined');
let failure = null;
const tex = new TeX({packages, formatError: (jax, err) => { failure = err.message; throw err; }});
const doc = mathjax.document('', {InputJax: tex, OutputJax: new SVG({fontCache: 'none'})});

let input = '';
process.stdin.on('data', (d) => { input += d; });
process.stdin.on('end', () => {
  const out = JSON.parse(input).map((s) => {
    failure = null;
    try {
      doc.convert(s, {display: true});
      return failure;
    } catch (e) {
      return failure || String(e.message || e);
    }
  });
  process.stdout.write(JSON.stringify(out));
});
