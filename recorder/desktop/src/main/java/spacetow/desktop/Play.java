package spacetow.desktop;

import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import spacetow.game.GameEvent;
import spacetow.game.GameSession;
import spacetow.game.Phase;
import spacetow.input.InputFrame;
import spacetow.level.EngineDefs;

/**
 * SpaceTow in a window: the session runs on the simulation thread at its fixed update rate, one
 * sampled {@link InputFrame} per update, and publishes a {@link ViewFrame} after each; the window
 * paints the latest; sounds follow the events. Every frame fed to the session is kept, in order,
 * so the playthrough can be recorded as a trace afterwards (same frames, same states).
 */
public final class Play implements DesktopWindow.Controller {
    static final String TITLE = "SpaceTow";

    private final GameSession session;
    private final String status;
    private final KeySampler keys = new KeySampler();
    private final List<InputFrame> played = new ArrayList<>();
    private final GameCanvas canvas;
    private final SimulationLoop loop;
    private final Sound sound;

    private Play(GameSession session, String status, boolean muted) {
        this.session = session;
        this.status = status;
        this.sound = Sound.open(muted);
        this.canvas = GameCanvas.create(RenderOptions.PLAIN.withMuted(muted));
        this.loop = new SimulationLoop("spacetow-simulation", periodNanos(session), this::tick, canvas::show);
        canvas.show(Frames.of(session, InputFrame.NONE, status));
    }

    /**
     * Plays {@code session} in a new window until the player quits through the pause prompt, and
     * returns the frames that drove each update, in order.
     *
     * @param status a line shown at the bottom of the view (e.g. where the recording goes); may be empty
     */
    public static List<InputFrame> run(GameSession session, String status, boolean muted) throws InterruptedException {
        Play play = new Play(session, status, muted);
        DesktopWindow window = DesktopWindow.open(TITLE, play.canvas, play,
                "Quit SpaceTow?");
        window.onFocusLost(play.keys::clear);
        play.canvas.addKeyListener(play.keys);
        play.loop.onFailure(() -> {
            play.sound.close();
            window.closeNow();
        });
        play.loop.start();
        window.awaitClosed();
        play.loop.join();
        if (play.loop.failure() != null) {
            throw play.loop.failure();
        }
        return List.copyOf(play.played);
    }

    /** Wall time per update: the current level's deltaT, so the game runs in real time. */
    private static long periodNanos(GameSession session) {
        WorldConfig config = EngineDefs.worldConfig(session.level().scene().world());
        return Math.round(config.deltaT() * 1e9);
    }

    /** One update: sample the keys, step the session, start the sounds, build the frame. Simulation thread only. */
    private ViewFrame tick() {
        InputFrame frame = keys.sample();
        int levelBefore = session.levelIndex();
        List<GameEvent> events = session.step(frame);
        if (session.levelIndex() != levelBefore) {
            loop.setPeriodNanos(periodNanos(session));
        }
        played.add(frame);
        sound.setThrusting(frame.thrust() && session.phase() == Phase.PLAYING && !session.isShipFrozen());
        sound.onEvents(events);
        return Frames.of(session, frame, status);
    }

    @Override
    public void pause() {
        loop.setPaused(true);
        sound.setThrusting(false);
    }

    @Override
    public void resume() {
        keys.clear();
        loop.setPaused(false);
    }

    @Override
    public void quit() {
        loop.stop();
        sound.close();
    }

    @Override
    public boolean toggleMute() {
        sound.setMuted(!sound.isMuted());
        return sound.isMuted();
    }
}
