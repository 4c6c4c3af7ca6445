// Answers WebGL 2's getParameter for the viewport, the scissor box and the
// blend state from values kept on this side (docs/web.md, "Speed"). The
// browser answers those by a round trip to its GPU process, which first
// finishes every command before it: ImGui's backend reads them back each frame,
// so without this the page's thread waited for the scene's drawing instead of
// stepping while it is drawn. The values are read once per context, then kept
// up to date by the calls that set them.
(() => {
  if (typeof WebGL2RenderingContext === "undefined") return;
  const gl2 = WebGL2RenderingContext.prototype, kept = new WeakMap();
  const boxes = [gl2.VIEWPORT, gl2.SCISSOR_BOX];
  const blend = [gl2.BLEND_SRC_RGB, gl2.BLEND_DST_RGB, gl2.BLEND_SRC_ALPHA, gl2.BLEND_DST_ALPHA,
                 gl2.BLEND_EQUATION_RGB, gl2.BLEND_EQUATION_ALPHA];
  const real = { getParameter: gl2.getParameter };
  function state(gl) {
    let s = kept.get(gl);
    if (!s) {
      s = new Map();
      for (const name of boxes.concat(blend)) s.set(name, real.getParameter.call(gl, name));
      kept.set(gl, s);
    }
    return s;
  }
  gl2.getParameter = function (name) {
    if (boxes.includes(name)) return new Int32Array(state(this).get(name));
    if (blend.includes(name)) return state(this).get(name);
    return real.getParameter.call(this, name);
  };
  // each setter calls the browser's, then records what it set (a context not
  // yet read keeps nothing: its first read asks the browser)
  function wrap(method, record) {
    real[method] = gl2[method];
    gl2[method] = function (...args) {
      real[method].apply(this, args);
      const s = kept.get(this);
      if (s) record(s, ...args);
    };
  }
  wrap("viewport", (s, x, y, w, h) => s.set(gl2.VIEWPORT, new Int32Array([x, y, w, h])));
  wrap("scissor", (s, x, y, w, h) => s.set(gl2.SCISSOR_BOX, new Int32Array([x, y, w, h])));
  wrap("blendFunc", (s, src, dst) => {
    s.set(gl2.BLEND_SRC_RGB, src).set(gl2.BLEND_SRC_ALPHA, src);
    s.set(gl2.BLEND_DST_RGB, dst).set(gl2.BLEND_DST_ALPHA, dst);
  });
  wrap("blendFuncSeparate", (s, src_rgb, dst_rgb, src_alpha, dst_alpha) => {
    s.set(gl2.BLEND_SRC_RGB, src_rgb).set(gl2.BLEND_DST_RGB, dst_rgb);
    s.set(gl2.BLEND_SRC_ALPHA, src_alpha).set(gl2.BLEND_DST_ALPHA, dst_alpha);
  });
  wrap("blendEquation", (s, mode) => s.set(gl2.BLEND_EQUATION_RGB, mode).set(gl2.BLEND_EQUATION_ALPHA, mode));
  wrap("blendEquationSeparate", (s, rgb, alpha) =>
    s.set(gl2.BLEND_EQUATION_RGB, rgb).set(gl2.BLEND_EQUATION_ALPHA, alpha));
})();
