package spacetow.desktop;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;

/**
 * The viewer's timeline: a bar across the bottom of the view from update 1 to the last, filled up
 * to the update shown, with the trace's events marked (crash red, tow attached green, tow broken
 * orange, respawn blue, win and level complete yellow) and its keyframes as small ticks, and the
 * update number, simulated time and speed above it. A click on the bar seeks there.
 *
 * @param marks the kind of the event marked at each update (the most telling one when several)
 * @param keyframes updates with a keyframe (drawn at most one tick per pixel column)
 */
record Timeline(long position, long length, double deltaT, NavigableMap<Long, String> marks,
        Keyframes keyframes, String speed, boolean playing, String check) implements Overlay {
    private static final Map<String, Color> COLOURS = Map.of("crash", new Color(0xff5040), "tow_attached",
            new Color(0x60e070), "tow_broken", new Color(0xffa040), "respawn", new Color(0x60a0ff), "win",
            new Color(0xffe060), "level_complete", new Color(0xffe060));
    private static final Color TRACK = new Color(255, 255, 255, 60);
    private static final Color DONE = new Color(0x8fd0ff);
    private static final Color BOX = new Color(0, 0, 0, 150);

    /** The marks of a trace's events ({@code /events} messages as their JSON text, per update), capped as {@link TimelineMarks} caps them. */
    static NavigableMap<Long, String> marks(NavigableMap<Long, List<String>> events) {
        TimelineMarks marks = new TimelineMarks();
        events.forEach((update, jsons) -> jsons.forEach(json -> marks.accept(json, update)));
        return marks.marks();
    }

    /** Where the bar is in a view of {@code width × height}: also the area a click seeks in. */
    static Rectangle bar(int width, int height) {
        int margin = Math.max(6, height / 40);
        int barHeight = Math.max(6, height / 45);
        return new Rectangle(margin, height - 3 * margin - barHeight, width - 2 * margin, barHeight);
    }

    /** The update a click at view x {@code x} seeks to, or -1 when the click is not on the bar. */
    static long updateAt(int x, int y, int width, int height, long length) {
        Rectangle bar = bar(width, height);
        Rectangle target = new Rectangle(bar.x, bar.y - bar.height, bar.width, 3 * bar.height);
        if (!target.contains(x, y) || length < 1) {
            return -1;
        }
        double f = (x - bar.x) / (double) Math.max(1, bar.width - 1);
        return Math.max(1, Math.min(length, 1 + Math.round(f * (length - 1))));
    }

    @Override
    public void paint(Graphics2D g, int width, int height) {
        Rectangle bar = bar(width, height);
        int margin = Math.max(6, height / 40);
        Font font = new Font(Font.SANS_SERIF, Font.BOLD, Math.max(9, Math.round(height / 34.0f)));
        g.setFont(font);
        FontMetrics fm = g.getFontMetrics();
        g.setColor(BOX);
        g.fillRoundRect(bar.x - margin / 2, bar.y - fm.getHeight() - margin, bar.width + margin,
                bar.height + fm.getHeight() + 3 * margin / 2, margin, margin);
        g.setColor(TRACK);
        g.fillRect(bar.x, bar.y, bar.width, bar.height);
        g.setColor(DONE);
        g.fillRect(bar.x, bar.y, xOf(position, bar) - bar.x, bar.height);
        g.setColor(Color.LIGHT_GRAY);
        paintKeyframes(g, bar);
        g.setStroke(new BasicStroke(Math.max(2.0f, bar.height / 4.0f)));
        for (Map.Entry<Long, String> mark : marks.entrySet()) {
            int x = xOf(mark.getKey(), bar);
            g.setColor(COLOURS.get(mark.getValue()));
            g.drawLine(x, bar.y - bar.height / 2, x, bar.y + bar.height);
        }
        g.setStroke(new BasicStroke(1.0f));
        int head = xOf(position, bar);
        g.setColor(Color.WHITE);
        g.fillRect(head - 1, bar.y - bar.height / 2, 3, 2 * bar.height);
        String left = String.format(java.util.Locale.ROOT, "update %d / %d   %.2f s   %s\u00d7   %s", position, length,
                position * deltaT, speed, playing ? "playing" : "paused");
        g.drawString(left, bar.x, bar.y - margin / 2);
        g.setColor(check.startsWith("DIVERGES") ? new Color(0xff5040) : new Color(0x80e080));
        g.drawString(check, bar.x + bar.width - fm.stringWidth(check), bar.y - margin / 2);
    }

    private void paintKeyframes(Graphics2D g, Rectangle bar) {
        int tick = Math.max(2, bar.height / 2);
        for (int x : keyframeColumns(bar)) {
            g.fillRect(x, bar.y + bar.height, 1, tick);
        }
    }

    /**
     * The pixel columns of the bar holding a keyframe, one tick each, found column by column from
     * the keyframes, so that the work and the drawing are bounded by the bar's width however many
     * keyframes the trace has.
     */
    List<Integer> keyframeColumns(Rectangle bar) {
        List<Integer> columns = new ArrayList<>();
        for (Long k = keyframes.higher(0); k != null; ) {
            int x = xOf(k, bar);
            if (x >= bar.x + bar.width) {
                break;
            }
            columns.add(x);
            if (length <= 1 || x + 1 >= bar.x + bar.width) {
                break;
            }
            k = keyframes.higher(Math.max(k, firstUpdateAt(x + 1, bar) - 1));
        }
        return columns;
    }

    /** The first update drawn at column {@code column} or right of it (length > 1, a column of the bar). */
    private long firstUpdateAt(int column, Rectangle bar) {
        double f = (column - bar.x - 0.5) / Math.max(1, bar.width - 1);
        long update = Math.max(1, 1 + (long) Math.floor(f * (length - 1)));
        while (update > 1 && xOf(update - 1, bar) >= column) {
            update--;
        }
        while (xOf(update, bar) < column) {
            update++;
        }
        return update;
    }

    private int xOf(long update, Rectangle bar) {
        if (length <= 1) {
            return bar.x;
        }
        return bar.x + (int) Math.round((update - 1) / (double) (length - 1) * (bar.width - 1));
    }
}
