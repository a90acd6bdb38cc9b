package spacetow.desktop;

import java.awt.event.KeyEvent;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.List;
import java.util.Optional;
import spacetow.game.GameEvent;
import spacetow.game.GameSession;
import spacetow.game.Phase;
import spacetow.input.InputFrame;

/**
 * SpaceTow in a window: the title screen with level select, attempts at a level played on the
 * simulation thread at the level's fixed update rate (one sampled {@link InputFrame} per update),
 * the pause banner, the outcome with the best run, restart, and quitting once every recording is
 * written.
 *
 * <p>Threads: key events arrive on the event thread; game keys go to the {@link KeySampler}, every
 * other key is queued to the simulation thread with {@link SimulationLoop#run}, which owns all of
 * this class's state. The loop is paused on every screen but play, so a window at the title,
 * paused or showing an outcome does no work at all. A level waits for the first key that flies the
 * ship (left, right or thrust) before its first update, so the window idles at no cost there too
 * and the run's time starts with the player; while playing, a frame that draws the same picture
 * as the last repainted one is not repainted.
 */
public final class Play implements DesktopWindow.Controller {
    static final String TITLE = "SpaceTow";

    /** Which screen the window shows. */
    enum Screen {
        TITLE, PLAYING, PAUSED, OUTCOME, QUITTING
    }


    private final Attempts attempts;
    private final List<PlayableLevel> levels;
    private final KeySampler keys = new KeySampler();
    private final GameCanvas canvas;
    private final SimulationLoop loop;
    private final Sound sound;
    private final BestRuns bestRuns;
    private DesktopWindow window;
    private volatile Screen screen = Screen.TITLE;
    private int selected;
    private Attempt attempt;
    private boolean keysShown;
    private boolean assist;
    private boolean firstAttempt = true;
    private boolean keysUntilFlying;
    private String notice;
    private Overlay outcome = Overlay.NONE;

    private Play(Attempts attempts, int firstLevel, boolean muted, BestRuns bestRuns) {
        this.attempts = attempts;
        this.levels = attempts.choices();
        this.selected = firstLevel - 1;
        this.bestRuns = bestRuns;
        this.notice = bestRuns.takeProblem();
        this.sound = Sound.open(muted);
        this.canvas = GameCanvas.create(RenderOptions.PLAIN.withMuted(muted).withHud(false));
        this.loop = new SimulationLoop("spacetow-simulation", 20_000_000L, this::tick, canvas::show);
        loop.setPaused(true);
        showTitle();
    }

    /**
     * Opens the window at the title screen (level {@code firstLevel} of {@code attempts}' levels
     * selected) and returns when the player has quit and every recording is written. Best runs are
     * kept in {@link BestRuns#defaultFile()}.
     */
    public static void run(Attempts attempts, int firstLevel, boolean muted) throws InterruptedException {
        Play play = new Play(attempts, firstLevel, muted, BestRuns.open(BestRuns.defaultFile()));
        if (play.notice != null) {
            System.err.println("spacetow: " + play.notice);
        }
        DesktopWindow window = DesktopWindow.open(TITLE, play.canvas, play);
        play.window = window;
        window.onFocusLost(play.keys::clear);
        play.canvas.addKeyListener(play.keys);
        play.loop.onFailure(() -> {
            play.sound.close();
            window.close();
        });
        play.loop.start();
        window.awaitClosed();
        play.loop.stop();
        play.loop.join();
        if (play.loop.failure() != null) {
            throw play.loop.failure();
        }
    }

    Screen screen() {
        return screen;
    }

    /** One update of the attempt being played; null (nothing to publish) on any other screen. Simulation thread. */
    private ViewFrame tick() {
        if (screen != Screen.PLAYING) {
            return null;
        }
        InputFrame frame = keys.sample();
        GameSession session = attempt.session();
        if (session.updates() == 0 && !frame.left() && !frame.right() && !frame.thrust()) {
            // Until the first key that flies, everything is frozen at its start: the level waits
            // (no update, nothing recorded, the clock of the run not started) and costs nothing.
            return null;
        }
        List<GameEvent> events = attempt.step(frame);
        sound.setThrusting(frame.thrust() && session.phase() == Phase.PLAYING && !session.isShipFrozen());
        sound.onEvents(events);
        for (GameEvent event : events) {
            if (event instanceof GameEvent.LevelComplete complete) {
                finishLevel(complete);
            }
        }
        if (screen != Screen.PLAYING) {
            return Frames.of(session, frame, "");
        }
        if (keysUntilFlying && !session.isShipFrozen()) {
            // The keys shown on first play go away once the ship flies.
            keysUntilFlying = false;
            keysShown = false;
            refreshOverlay();
        }
        return Frames.of(session, frame, attempt.status());
    }

    /** The level is complete: pause, keep the best run, show the outcome, complete the recording. */
    private void finishLevel(GameEvent.LevelComplete complete) {
        GameSession session = attempt.session();
        long updates = session.updates();
        BestRuns.Run run = new BestRuns.Run(updates, updates * attempt.deltaT(), complete.fuelUsed());
        String key = BestRuns.key(levels.get(attempt.levelNumber() - 1).bestRunId(), assist);
        Optional<BestRuns.Run> previous = bestRuns.best(key);
        boolean newBest = bestRuns.offer(key, run);
        String problem = bestRuns.takeProblem();
        if (problem != null) {
            System.err.println("spacetow: " + problem);
        }
        screen = Screen.OUTCOME;
        loop.setPaused(true);
        canvas.setOptions(canvas.options().withHud(false));
        sound.setThrusting(false);
        boolean last = attempt.levelNumber() >= levels.size();
        String title = session.level().title();
        outcome = PlayScreens.outcome(title, run, previous, newBest, last, attempt.isRecorded() ? "saving the recording ..." : "");
        refreshOverlay();
        String saved = endAttempt();
        outcome = PlayScreens.outcome(title, run, previous, newBest, last, saved);
        refreshOverlay();
    }

    /** Completes the current attempt's recording; returns what to tell the player ("" when not recording). */
    private String endAttempt() {
        if (attempt == null) {
            return "";
        }
        Attempt ended = attempt;
        attempt = null;
        try {
            attempts.finish(ended);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        List<String> report = attempts.report();
        if (!ended.isRecorded() || report.isEmpty()) {
            return "";
        }
        String last = report.get(report.size() - 1);
        return last.startsWith("recorded ") ? "recording saved to " + ended.fileName() : last;
    }

    private void start(int levelIndex) {
        if (attempt != null) {
            screen = Screen.QUITTING;
            canvas.setOverlay(PlayScreens.saving("saving the recording ..."));
            endAttempt();
        }
        selected = levelIndex;
        try {
            attempt = attempts.start(levelIndex + 1, assist);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot start recording level " + (levelIndex + 1) + ": " + e.getMessage(), e);
        }
        keys.clear();
        keysShown = firstAttempt || keysShown;
        keysUntilFlying = firstAttempt;
        firstAttempt = false;
        canvas.setOptions(canvas.options().withHud(true));
        canvas.show(Frames.of(attempt.session(), InputFrame.NONE, attempt.status()));
        loop.setPeriodNanos(attempt.periodNanos());
        screen = Screen.PLAYING;
        refreshOverlay();
        loop.setPaused(false);
    }

    private void showTitle() {
        if (attempt != null) {
            screen = Screen.QUITTING;
            canvas.setOverlay(PlayScreens.saving("saving the recording ..."));
            endAttempt();
        }
        screen = Screen.TITLE;
        loop.setPaused(true);
        sound.setThrusting(false);
        canvas.setOptions(canvas.options().withHud(false));
        GameSession preview = new GameSession(List.of(levels.get(selected).level()), 0, 0);
        canvas.show(Frames.of(preview, InputFrame.NONE, ""));
        refreshOverlay();
    }

    private void pause(boolean on) {
        screen = on ? Screen.PAUSED : Screen.PLAYING;
        if (on) {
            sound.setThrusting(false);
        } else {
            keys.clear();
        }
        loop.setPaused(on);
        refreshOverlay();
    }

    private void quit() {
        screen = Screen.QUITTING;
        loop.setPaused(true);
        if (attempt != null && attempt.isRecorded()) {
            canvas.setOverlay(PlayScreens.saving("saving the recording ..."));
        }
        endAttempt();
        sound.close();
        loop.stop();
        window.close();
    }

    /** Sets the overlay for the current screen. Simulation thread. */
    private void refreshOverlay() {
        Overlay overlay = switch (screen) {
            case TITLE -> PlayScreens.title(levels, selected, bestRuns, assist, notice);
            case PLAYING -> Overlay.NONE;
            case PAUSED -> PlayScreens.pause();
            case OUTCOME -> outcome;
            case QUITTING -> Overlay.NONE;
        };
        if (keysShown && (screen == Screen.PLAYING || screen == Screen.PAUSED || screen == Screen.TITLE)) {
            overlay = overlay.then(PlayScreens.keys());
        }
        canvas.setOverlay(overlay);
    }

    /** A key that is not the window's own: handled on the simulation thread. */
    @Override
    public void keyPressed(KeyEvent e) {
        int code = e.getKeyCode();
        loop.run(() -> key(code));
    }

    private void key(int code) {
        switch (PlayKeys.action(screen, code)) {
            case TOGGLE_KEYS -> {
                keysShown = !keysShown;
                keysUntilFlying = false;
                refreshOverlay();
            }
            case PREVIOUS_LEVEL -> select(selected - 1);
            case NEXT_LEVEL -> select(selected + 1);
            case SELECT -> {
                int index = PlayKeys.levelIndex(code);
                if (index < levels.size()) {
                    select(index);
                }
            }
            case TOGGLE_ASSIST -> {
                assist = !assist;
                refreshOverlay();
            }
            case START -> start(selected);
            case PAUSE -> pause(true);
            case RESUME -> pause(false);
            case RESTART -> start(selected);
            case TITLE -> showTitle();
            case CONTINUE -> {
                if (selected + 1 < levels.size()) {
                    start(selected + 1);
                } else {
                    showTitle();
                }
            }
            case QUIT -> quit();
            case RECORD_FROM_HERE -> recordFromHere();
            case NOTHING -> {
            }
        }
    }

    /** F5 while playing: record the attempt from its current state on (nothing when it is recorded already). */
    private void recordFromHere() {
        try {
            if (attempts.recordFromHere(attempt) != null) {
                refreshOverlay();
            }
        } catch (IOException e) {
            // The game goes on unrecorded; the terminal says why, as it does for the best-runs file.
            System.err.println("spacetow: cannot start recording: " + e.getMessage());
        }
    }

    private void select(int index) {
        selected = Math.floorMod(index, levels.size());
        showTitle();
    }

    /** The close button quits from any screen (recordings are written first). */
    @Override
    public void closeRequested() {
        loop.run(this::quit);
    }

    @Override
    public boolean toggleMute() {
        sound.setMuted(!sound.isMuted());
        return sound.isMuted();
    }
}
