// Typeset TeX strings with MathJax 2.7 (mathjax-node: the MathJax of nbconvert's default
// HTML export and of the classic notebook) and report the first error of each.
// stdin: a JSON list of TeX strings (display math); stdout: a JSON list of null or the error.
const mjAPI = require('mathjax-node');
mjAPI.config({MathJax: {TeX: {extensions: ['AMSmath.js', 'AMSsymbols.js'],
                              noErrors: {disabled: true}, noUndefined: {disabled: true}}},
              undefinedCharError: true});
mjAPI.start();
let input = '';
process.stdin.on('data', (d) => { input += d; });
process.stdin.on('end', async () => {
  const out = [];
  for (const s of JSON.parse(input)) {
    try {
      const r = await mjAPI.typeset({math: s, format: 'TeX', mml: true});
      out.push(r.errors ? String(r.errors) : null);
    } catch (e) {
      out.push(String(e && e.length ? e.join('; ') : (e.message || e)));
    }
  }
  process.stdout.write(JSON.stringify(out));
});
