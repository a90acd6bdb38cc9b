package spacetow.desktop;

import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.util.NavigableMap;
import java.util.Locale;

/**
 * A game trace played in the window, without any of the game's prompts (nobody plays here). Keys:
 * Space pauses and resumes; Right or period steps one update forward and Left or comma one back
 * (pausing first), with Shift five seconds; Page Down and Page Up seek to the next and previous
 * keyframe; Home and End go to the first and last update; + and − (or ] and [) change speed from
 * ¼× to 8×; F3 toggles the debug overlay; Escape or Q closes. A click on the timeline seeks there.
 * The timeline shows the update, the simulated time, the speed, the trace's events and keyframes,
 * and whether the re-simulation still matches the trace. A paused viewer does no work.
 */
public final class Viewer implements DesktopWindow.Controller {
    static final String TITLE = "SpaceTow trace viewer";
    /** Playback speeds; index {@link #NORMAL} is real time. */
    private static final double[] SPEEDS = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0};
    private static final int NORMAL = 2;
    /** Seeks longer than this many updates forward show a notice while they run. */
    private static final long SEEK_NOTICE_UPDATES = 500;

    private final TracePlayback playback;
    private final String name;
    private final GameCanvas canvas;
    private final SimulationLoop loop;
    private final long basePeriod;
    private volatile int speed = NORMAL;
    private volatile boolean playing = true;

    private final NavigableMap<Long, String> marks;
    private final double deltaT;
    private DesktopWindow window;

    private Viewer(TraceWindows trace, String name) {
        this.playback = new TracePlayback(trace);
        this.name = name;
        this.marks = trace.marks();
        this.deltaT = trace.run().config().deltaT();
        this.canvas = GameCanvas.create(RenderOptions.PLAIN.withPrompts(false));
        this.basePeriod = Math.round(trace.run().config().deltaT() * 1e9);
        this.loop = new SimulationLoop("spacetow-viewer", basePeriod, this::tick, canvas::show);
        playback.seek(1);
        canvas.show(frame());
    }

    /** Opens {@code trace} (named {@code name} in the status line) and plays it until the user quits. */
    public static void run(TraceWindows trace, String name) throws InterruptedException {
        Viewer viewer = new Viewer(trace, name);
        DesktopWindow window = DesktopWindow.open(TITLE + " \u2014 " + name, viewer.canvas, viewer);
        viewer.window = window;
        viewer.canvas.addMouseListener(new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                viewer.clicked(e.getX(), e.getY());
            }
        });
        viewer.loop.onFailure(window::close);
        viewer.loop.start();
        window.awaitClosed();
        viewer.loop.join();
        if (viewer.loop.failure() != null) {
            throw viewer.loop.failure();
        }
    }

    /**
     * One tick at the current speed: 1 update per period below 1×, several per period above; null
     * (nothing to repaint) while paused. Simulation thread.
     */
    private ViewFrame tick() {
        if (!playing) {
            return null;
        }
        double s = SPEEDS[speed];
        int steps = s > 1.0 ? (int) s : 1;
        for (int i = 0; i < steps; i++) {
            playback.step();
        }
        if (playback.position() >= playback.length()) {
            playing = false;
        }
        return frame();
    }

    /** The frame shown now, with the timeline set to match. */
    private ViewFrame frame() {
        canvas.setOverlay(new Timeline(playback.position(), playback.length(), deltaT, marks, playback.keyframes(),
                speedText(SPEEDS[speed]), playing, check()));
        return playback.frame(status());
    }

    /** "matches trace" or "DIVERGES at update N". */
    private String check() {
        long diverged = playback.divergedAt();
        return diverged == 0 ? "matches trace" : "DIVERGES at update " + diverged;
    }

    /** The status line under the timeline: the file and the keys. */
    String status() {
        return name + "   Space play/pause   \u2190 \u2192 step   click the bar to seek   + \u2212 speed   Esc close";
    }

    /** A click in the window: on the timeline it seeks there. Event thread. */
    private void clicked(int x, int y) {
        Viewport view = Viewport.fit(canvas.getWidth(), canvas.getHeight());
        long update = Timeline.updateAt(x - view.x(), y - view.y(), view.width(), view.height(), playback.length());
        if (update > 0) {
            seek(update);
        }
    }

    private static String speedText(double s) {
        return s >= 1.0 ? String.format(Locale.ROOT, "%.0f", s) : String.format(Locale.ROOT, "%.2f", s);
    }

    /** Runs {@code task} on the simulation thread, then shows the resulting frame. */
    private void control(Runnable task) {
        loop.run(() -> {
            task.run();
            canvas.show(frame());
        });
    }

    /** Seeks to {@code update} on the simulation thread, pausing playback. */
    void seek(long update) {
        control(() -> seekNow(update));
    }

    /**
     * Pauses and seeks (simulation thread). Going back re-simulates from the start, which takes a
     * while on a long trace, so the current picture says so meanwhile.
     */
    private void seekNow(long update) {
        playing = false;
        long target = Math.max(1, Math.min(playback.length(), update));
        if (target < playback.position() || target - playback.position() > SEEK_NOTICE_UPDATES) {
            canvas.show(playback.frame("seeking to update " + target + " ..."));
        }
        playback.seek(target);
    }

    @Override
    public void keyPressed(KeyEvent e) {
        switch (e.getKeyCode()) {
            case KeyEvent.VK_SPACE -> control(() -> {
                boolean play = !playing;
                if (play && playback.position() >= playback.length()) {
                    seekNow(1);
                }
                playing = play;
            });
            case KeyEvent.VK_RIGHT, KeyEvent.VK_PERIOD -> {
                if (e.isShiftDown()) {
                    control(() -> seekNow(playback.position() + jump()));
                } else {
                    control(() -> {
                        playing = false;
                        playback.step();
                    });
                }
            }
            case KeyEvent.VK_LEFT, KeyEvent.VK_COMMA -> {
                long by = e.isShiftDown() ? jump() : 1;
                control(() -> seekNow(playback.position() - by));
            }
            case KeyEvent.VK_ESCAPE, KeyEvent.VK_Q -> closeRequested();
            case KeyEvent.VK_PAGE_DOWN -> control(() -> {
                Long next = playback.keyframes().higher(playback.position());
                seekNow(next == null ? playback.length() : next);
            });
            case KeyEvent.VK_PAGE_UP -> control(() -> {
                Long previous = playback.keyframes().lower(playback.position());
                seekNow(previous == null ? 1 : previous);
            });
            case KeyEvent.VK_HOME -> seek(1);
            case KeyEvent.VK_END -> seek(playback.length());
            case KeyEvent.VK_PLUS, KeyEvent.VK_EQUALS, KeyEvent.VK_ADD, KeyEvent.VK_CLOSE_BRACKET -> changeSpeed(1);
            case KeyEvent.VK_MINUS, KeyEvent.VK_SUBTRACT, KeyEvent.VK_OPEN_BRACKET -> changeSpeed(-1);
            default -> {
            }
        }
    }

    private void changeSpeed(int by) {
        control(() -> {
            speed = Math.max(0, Math.min(SPEEDS.length - 1, speed + by));
            double s = SPEEDS[speed];
            loop.setPeriodNanos(s < 1.0 ? Math.round(basePeriod / s) : basePeriod);
        });
    }

    /** Updates in five seconds of the trace (the Shift+arrow jump). */
    private long jump() {
        return Math.max(1, Math.round(5.0 / deltaT));
    }

    @Override
    public void closeRequested() {
        loop.stop();
        window.close();
    }

    @Override
    public boolean toggleMute() {
        // The viewer plays no sound, so there is nothing to mute.
        return false;
    }
}
