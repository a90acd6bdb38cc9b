package spacetow.desktop;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import spacetow.desktop.Card.Place;
import spacetow.desktop.Card.Row;

/** The cards the game window shows: title screen, keys, pause banner, outcome and saving notices. */
final class PlayScreens {
    /** Every key of the game, as the keys card and docs/desktop.md list them. */
    static final List<Row> KEYS = List.of(
            new Row("\u2190 \u2192  or  A D", "turn the ship"),
            new Row("\u2191  or  W", "thrust"),
            new Row("Space", "attach the tow line (when in range)"),
            new Row("any key", "fly again after a crash"),
            new Row("Esc  or  P", "pause"),
            new Row("R", "restart the level"),
            new Row("H  or  F1", "show or hide these keys"),
            new Row("F11", "fullscreen"),
            new Row("F3", "debug overlay"),
            new Row("F5", "record from here"),
            new Row("M", "sound on or off"));

    private PlayScreens() {
    }

    /** The title screen: the levels with their best runs, the selected one marked. */
    static Card title(List<PlayableLevel> levels, int selected, BestRuns best, boolean assist, String notice) {
        List<Row> rows = new ArrayList<>();
        rows.add(Row.text("Fly into the cave and tow the payload out."));
        rows.add(Row.text(""));
        for (int i = 0; i < levels.size(); i++) {
            PlayableLevel level = levels.get(i);
            String mark = i == selected ? "\u25b6 " + (i + 1) : "   " + (i + 1);
            String bestText = best.best(BestRuns.key(level.bestRunId(), assist)).map(r -> "   best " + run(r)).orElse("");
            rows.add(new Row(mark, level.level().title() + bestText));
        }
        rows.add(Row.text(""));
        rows.add(new Row("\u2191 \u2193  or  1-" + levels.size(), "choose a level"));
        rows.add(new Row("Enter", "play"));
        rows.add(new Row("A", "flight assist (damped turning): " + (assist ? "on" : "off")));
        rows.add(new Row("H", "keys     F11  fullscreen     Q  quit"));
        if (notice != null) {
            rows.add(Row.text(""));
            rows.add(Row.text(notice));
        }
        return new Card("SpaceTow", rows, Place.CENTRE);
    }

    /** The keys, at the left edge while playing. */
    static Card keys() {
        return new Card("Keys", KEYS, Place.LEFT);
    }

    /** The pause banner along the top: the ship in the middle stays in sight. */
    static Card pause() {
        return new Card("Paused", List.of(Row.text("Esc or P  resume      R  restart      T  title screen      Q  quit")),
                Place.TOP);
    }

    /**
     * The level's outcome: its time and fuel, the best run so far, and what to press next.
     *
     * @param previousBest the best run before this one, if any
     * @param saving what the recording is doing ("saving ...", "saved to ..."), or empty
     */
    static Card outcome(String levelTitle, BestRuns.Run run, Optional<BestRuns.Run> previousBest, boolean newBest,
            boolean lastLevel, String saving) {
        List<Row> rows = new ArrayList<>();
        rows.add(new Row("Time", String.format(Locale.ROOT, "%.2f s", run.seconds())));
        rows.add(new Row("Fuel used", String.format(Locale.ROOT, "%.1f N\u00b7s", run.fuel())));
        if (newBest) {
            rows.add(new Row("Best run", previousBest.map(p -> "new best!  (was " + run(p) + ")").orElse("new best!")));
        } else {
            rows.add(new Row("Best run", previousBest.map(PlayScreens::run).orElse("")));
        }
        rows.add(Row.text(""));
        rows.add(new Row("Enter", lastLevel ? "title screen" : "next level"));
        rows.add(new Row("R", "fly it again"));
        rows.add(new Row("Esc", "title screen      Q  quit"));
        if (!saving.isEmpty()) {
            rows.add(Row.text(""));
            rows.add(Row.text(saving));
        }
        return new Card(levelTitle + " complete!", rows, Place.CENTRE);
    }

    /** A notice in the middle while the window waits for the recording to be written. */
    static Card saving(String what) {
        return new Card("Saving", List.of(Row.text(what)), Place.CENTRE);
    }

    private static String run(BestRuns.Run r) {
        return String.format(Locale.ROOT, "%.2f s, %.1f N\u00b7s", r.seconds(), r.fuel());
    }
}
