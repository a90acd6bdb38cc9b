package spacetow.desktop;

import java.awt.image.BufferedImage;
import spacetow.trace.Trace;

/**
 * One update of a game trace drawn off screen, exactly as the window would draw it: works with
 * {@code -Djava.awt.headless=true} (no display), for the {@code render} command and level pictures.
 */
public final class FrameRender {
    private FrameRender() {
    }

    /**
     * The picture after update {@code update} (1 .. the trace's length) of {@code trace}, read a
     * window at a time as the viewer reads it (only the windows from the nearest keyframe to the
     * update).
     *
     * @param debug draw the debug overlay
     * @param fitLevel show the whole level instead of the camera's view
     */
    public static BufferedImage render(TraceWindows trace, long update, int width, int height, boolean debug,
            boolean fitLevel) {
        check(trace, update, width, height);
        TracePlayback playback = new TracePlayback(trace);
        playback.seek(update);
        ViewFrame frame = playback.frame("");
        return new SceneRenderer().image(width, height, frame, new RenderOptions(debug, false, fitLevel, true, true));
    }

    /** As above, of a trace already in memory. */
    public static BufferedImage render(Trace trace, long update, int width, int height, boolean debug, boolean fitLevel) {
        return render(TraceWindows.whole(trace), update, width, height, debug, fitLevel);
    }

    /** Rejects an update outside 1 .. the trace's length or a non-positive size, naming the value. */
    public static void check(TraceWindows trace, long update, int width, int height) {
        if (update < 1 || update > trace.length()) {
            throw new IllegalArgumentException("--update must be from 1 to " + trace.length() + " but was " + update);
        }
        if (width < 16 || width > 8192 || height < 16 || height > 8192) {
            throw new IllegalArgumentException("image size must be from 16 to 8192 pixels each way but was " + width
                    + " \u00d7 " + height);
        }
    }
}
