/**
 * Each SplineLab widget's ES module (its anywidget `_esm`): a loader of a few hundred bytes. The
 * front end itself (static/widget.js, the whole app with the wasm core, about 1.7 MB) is the `code`
 * of one model per kernel, which every widget names in its `_front_end` trait ("IPY_MODEL_<id>"),
 * so that a notebook's saved widget state (nbconvert's static HTML, the .ipynb's metadata) holds
 * it once, not once per widget. The loader imports that code once per page and model, from a
 * blob: URL as anywidget imports an `_esm`, and renders the widget with it.
 */
const MODEL_REFERENCE = 'IPY_MODEL_';
/** The front ends imported on this page, by their code's model: shared by every widget's loader. */
const imported = (globalThis[Symbol.for('spline-lab.front-ends')] ??= new WeakMap());

async function frontEnd(model) {
  const reference = model.get('_front_end');
  if (typeof reference !== 'string' || !reference.startsWith(MODEL_REFERENCE)) {
    throw new Error(`Spline Lab's widget names no front end (its _front_end is ${JSON.stringify(reference)})`);
  }
  const codeModel = await model.widget_manager.get_model(reference.slice(MODEL_REFERENCE.length));
  let module = imported.get(codeModel);
  if (module === undefined) {
    const url = URL.createObjectURL(new Blob([codeModel.get('code')], { type: 'text/javascript' }));
    module = import(/* @vite-ignore */ url);
    imported.set(codeModel, module);
  }
  return (await module).default;
}

export default {
  async render(props) {
    return (await frontEnd(props.model)).render(props);
  },
};
