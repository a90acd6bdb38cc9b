package spacetow.desktop;

import java.util.Collections;
import java.util.List;
import java.util.NavigableMap;
import java.util.TreeMap;
import java.util.function.ObjLongConsumer;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The timeline's marks, gathered from a trace's events as they are read: at each update the most
 * telling kind of event marked there. At most {@link #CAP} updates are marked, those with the
 * lowest update numbers, whatever order the events arrive in, so a file of many small events
 * cannot decide how much the viewer keeps; events at later updates are dropped once the cap is
 * full (the bar is a few hundred pixels wide, so more marks would not be told apart anyway).
 */
final class TimelineMarks implements ObjLongConsumer<String> {
    /** The most updates marked. */
    static final int CAP = 4096;
    private static final Pattern KIND = Pattern.compile("\"kind\":\"([a-z_]+)\"");
    /** Event kinds marked, from least to most telling: a later kind wins at the same update. */
    private static final List<String> MARKED = List.of("tow_broken", "tow_attached", "respawn", "crash", "win",
            "level_complete");

    private final TreeMap<Long, String> marks = new TreeMap<>();

    /** Takes the event {@code json} (its JSON text) of update {@code update}. */
    @Override
    public void accept(String json, long update) {
        Matcher m = KIND.matcher(json);
        if (!m.find() || !MARKED.contains(m.group(1))) {
            return;
        }
        String kind = m.group(1);
        String kept = marks.get(update);
        if (kept != null) {
            if (MARKED.indexOf(kind) > MARKED.indexOf(kept)) {
                marks.put(update, kind);
            }
            return;
        }
        if (marks.size() < CAP) {
            marks.put(update, kind);
        } else if (update < marks.lastKey()) {
            marks.pollLastEntry();
            marks.put(update, kind);
        }
    }

    /** The marks gathered: event kind by update. */
    NavigableMap<Long, String> marks() {
        return Collections.unmodifiableNavigableMap(marks);
    }
}
