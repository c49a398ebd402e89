// The program the page compiles, assembled as the host assembles it
// (app/gl/shader_source.cpp): the ES header, the view's #defines, the
// tracer's prelude when the student's file includes the tracer, then the
// student's file with each #include replaced by the library's text (which
// the server generated from shaders/). Each line of the result remembers
// where it came from, so that a compiler message lands on the student's line.

const INCLUDE = /^\s*#\s*include\s*(.*)$/;
const QUOTED = /^"([^"]+)"\s*(\/\/.*)?$/;

export function assemble({ header, defines, student, library, studentName }) {
  const text = [];
  const where = [];
  const errors = [];
  const push = (line, file, n, mine) => {
    text.push(line);
    where.push({ file, line: n, student: !!mine });
  };
  header.split('\n').forEach((l, i) => push(l, '<header>', i + 1));
  defines.replace(/\n$/, '').split('\n').forEach((l, i) => push(l, '<defines>', i + 1));
  const lines = student.split('\n');
  const pushLibrary = (name) => {
    const piece = library[name];
    piece.text.replace(/\n$/, '').split('\n').forEach((l, i) => {
      const [file, n] = piece.lines[i] || [0, 0];
      push(l, piece.names[file] || name, n);
    });
  };
  const includesTracer = lines.some((l) => {
    const m = INCLUDE.exec(l);
    const q = m && QUOTED.exec(m[1]);
    return q && q[1] === 'whitted.frag.glsl';
  });
  if (includesTracer) pushLibrary('lib/prelude.glsl');
  lines.forEach((l, i) => {
    const m = INCLUDE.exec(l);
    if (!m) return push(l, studentName, i + 1, true);
    const q = QUOTED.exec(m[1]);
    if (!q) {
      errors.push({ line: i + 1, message: 'malformed #include; write #include "file.glsl"' });
      return push('', studentName, i + 1, true);
    }
    const name = q[1].replace(/^\.\//, '');
    if (!library[name]) {
      errors.push({ line: i + 1, message: `#include "${name}": the page has only the tracer's library (whitted.frag.glsl, lib/*.glsl); put your code in this file` });
      return push('', studentName, i + 1, true);
    }
    pushLibrary(name);
  });
  return { text: text.join('\n') + '\n', where, errors };
}

// A compiler's log ("ERROR: 0:123: 'x' : undeclared identifier") as
// messages with the student's line where the line is the student's, else
// the library file's name and line.
export function mapLog(log, where) {
  const out = [];
  for (const raw of log.split('\n')) {
    const line = raw.replace(/\0/g, '').trim();
    if (!line) continue;
    const m = /^(ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/.exec(line);
    if (!m) {
      out.push({ severity: 'error', message: line, line: 0, file: '' });
      continue;
    }
    const w = where[Number(m[2]) - 1];
    const severity = m[1] === 'ERROR' ? 'error' : 'warning';
    if (w && w.student) out.push({ severity, message: m[3], line: w.line, file: '' });
    else out.push({ severity, message: m[3], line: 0, file: w ? `${w.file}:${w.line}` : `line ${m[2]}` });
  }
  return out;
}
