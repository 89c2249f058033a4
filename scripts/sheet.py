"""Frames of a ParaView view at chosen times, laid out as one PNG sheet (for kinogram.py and
debris_view.py, run with pvpython; no ParaView import here)."""
import os


def white_view(get_view, size):
    """A render view of `size` pixels on a white background without the orientation axes;
    `get_view` is ParaView's GetActiveViewOrCreate."""
    view = get_view("RenderView")
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    return view


def render_frames(view, available, times, out_dir, prefix, size, render, save):
    """Renders `view` at the frame nearest each of `times` (of the reader's `available` ones)
    into hidden PNGs in out_dir; returns [(file, time)]. `render` and `save` are ParaView's
    Render and SaveScreenshot."""
    os.makedirs(out_dir, exist_ok=True)
    frames = []
    for k, t in enumerate(times):
        tt = min(available, key=lambda a: abs(a - t)) if available else t
        view.ViewTime = tt
        render(view)
        name = os.path.join(out_dir, ".%s_%d.png" % (prefix, k))
        save(name, view, ImageResolution=size)
        frames.append((name, tt))
    return frames


def assemble(frames, output, title, rows, cols, figsize, time_format="t = %.1f ms"):
    """The frames in a rows x cols sheet with their times, titled, to `output`; removes them."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(rows, cols, figsize=figsize, squeeze=False)
    for ax, (name, tt) in zip(axes.flat, frames):
        ax.imshow(mpimg.imread(name))
        ax.set_title(time_format % tt, fontsize=11)
        ax.axis("off")
        os.remove(name)
    fig.suptitle(title, fontsize=12)
    fig.tight_layout()
    fig.savefig(output, dpi=100)
