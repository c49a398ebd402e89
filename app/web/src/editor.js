// The code editor: CodeMirror 6 with GLSL highlighting (the C-like legacy
// mode's `shader` dialect), line numbers and the compiler's messages as
// diagnostics at their lines.
import { EditorView, basicSetup } from 'codemirror';
import { keymap } from '@codemirror/view';
import { indentWithTab } from '@codemirror/commands';
import { StreamLanguage } from '@codemirror/language';
import { shader } from '@codemirror/legacy-modes/mode/clike';
import { lintGutter, setDiagnostics } from '@codemirror/lint';

export function makeEditor(parent, text, onChange) {
  const view = new EditorView({
    doc: text,
    parent,
    extensions: [
      basicSetup,
      keymap.of([indentWithTab]),
      StreamLanguage.define(shader),
      lintGutter(),
      EditorView.updateListener.of((u) => {
        if (u.docChanged) onChange(u.state.doc.toString());
      }),
    ],
  });
  return {
    view,
    text: () => view.state.doc.toString(),
    setText: (t) => view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: t } }),
    // messages: [{ line (1-based, 0: not the student's), message, severity }]
    mark(messages) {
      const doc = view.state.doc;
      const diagnostics = messages
        .filter((m) => m.line >= 1 && m.line <= doc.lines)
        .map((m) => {
          const l = doc.line(m.line);
          return { from: l.from, to: Math.max(l.from, l.to), severity: m.severity || 'error', message: m.message };
        });
      view.dispatch(setDiagnostics(view.state, diagnostics));
    },
  };
}
