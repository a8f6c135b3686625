// The shader editor: CodeMirror 6 with C-family highlighting (GLSL is close enough), the
// driver's errors as diagnostics at their lines, and live editing: the text is applied a moment
// after typing stops, or at once with Ctrl+Enter. The page keeps drawing with the last good
// program while the text does not build.
import { EditorView, basicSetup } from 'codemirror';
import { keymap } from '@codemirror/view';
import { cpp } from '@codemirror/lang-cpp';
import { setDiagnostics } from '@codemirror/lint';

export function createEditor(parent, text, apply) {
  let timer = 0;
  const run = () => { clearTimeout(timer); apply(view.state.doc.toString()); return true; };
  const view = new EditorView({
    doc: text,
    parent,
    extensions: [
      basicSetup,
      cpp(),
      keymap.of([{ key: 'Mod-Enter', run }]),
      EditorView.updateListener.of((u) => {
        if (!u.docChanged || u.transactions.some((t) => t.isUserEvent('set'))) return;
        clearTimeout(timer);
        timer = setTimeout(run, 500);
      }),
    ],
  });
  return {
    text: () => view.state.doc.toString(),
    setText: (t) => view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: t },
      userEvent: 'set' }),
    // [{line, message}] (1-based lines) as error diagnostics; [] clears them.
    setDiagnostics: (list) => {
      const doc = view.state.doc;
      const found = list.filter((d) => d.line >= 1 && d.line <= doc.lines).map((d) => {
        const line = doc.line(d.line);
        return { from: line.from, to: line.to, severity: 'error', message: d.message };
      });
      view.dispatch(setDiagnostics(view.state, found));
    },
  };
}
