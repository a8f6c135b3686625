// The page's recording (the header's record button): the canvas through the browser's
// MediaRecorder as a WebM clip (VP9 where the browser has it), downloaded when it stops.
export const recording = { recorder: null, chunks: [], last: null };

export function recordButton(canvas, name) {
  const button = document.getElementById('record');
  const stop = () => recording.recorder.stop();
  const start = () => {
    const type = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm']
      .find((t) => MediaRecorder.isTypeSupported(t));
    const recorder = new MediaRecorder(canvas.captureStream(60), type ? { mimeType: type } : {});
    recording.chunks = [];
    recorder.ondataavailable = (e) => { if (e.data.size) recording.chunks.push(e.data); };
    recorder.onstop = () => {
      const blob = new Blob(recording.chunks, { type: recorder.mimeType || 'video/webm' });
      const a = document.createElement('a');
      a.href = URL.createObjectURL(blob);
      a.download = `${name().replace(/.*\//, '').replace(/\.json$/, '')}.webm`;
      recording.last = { size: blob.size, type: blob.type, name: a.download };
      a.click();
      recording.recorder = null;
      button.textContent = 'record';
    };
    recorder.start(250);
    recording.recorder = recorder;
    button.textContent = 'stop';
  };
  button.onclick = () => (recording.recorder ? stop() : start());
}
