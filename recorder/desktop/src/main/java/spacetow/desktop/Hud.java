package spacetow.desktop;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import spacetow.game.Phase;

/**
 * The heads-up display over the game view: level title and fuel used along the top, the message of
 * the moment in the middle (tow in range, crashed — press any key, level complete, game complete),
 * interlude text in a box below it, and the run's status line at the bottom. Text sizes follow the
 * view height, so the HUD scales with the window like the rest of the picture.
 */
final class Hud {
    private static final Color TEXT = new Color(0xf0f0f0);
    private static final Color DIM = new Color(0xa0a8b8);
    private static final Color MESSAGE = new Color(0xffd860);
    private static final Color ALERT = new Color(0xff6050);
    private static final Color BOX = new Color(0, 0, 0, 170);

    private Hud() {
    }

    /** Paints the HUD for {@code frame} into a view of {@code width × height} pixels. */
    static void paint(Graphics2D g, int width, int height, ViewFrame frame, RenderOptions options) {
        float size = Math.max(9.0f, height / 28.0f);
        Font font = new Font(Font.SANS_SERIF, Font.BOLD, Math.round(size));
        Font small = font.deriveFont(Font.PLAIN, Math.max(8.0f, size * 0.75f));
        int margin = Math.round(size * 0.6f);

        g.setFont(font);
        FontMetrics fm = g.getFontMetrics();
        shadowed(g, frame.levelTitle(), margin, margin + fm.getAscent(), TEXT);
        String fuel = "Fuel used " + String.format(Locale.ROOT, "%.1f", frame.levelFuel()) + " N\u00b7s";
        shadowed(g, fuel, width - margin - fm.stringWidth(fuel), margin + fm.getAscent(), TEXT);

        g.setFont(small);
        FontMetrics sm = g.getFontMetrics();
        List<String> flags = new ArrayList<>();
        if (options.muted()) {
            flags.add("muted (M)");
        }
        if (options.debug()) {
            flags.add("debug (F3)");
        }
        if (!flags.isEmpty()) {
            String line = String.join("  ", flags);
            shadowed(g, line, width - margin - sm.stringWidth(line), margin + fm.getHeight() + sm.getAscent(), DIM);
        }
        if (!frame.status().isEmpty()) {
            shadowed(g, frame.status(), margin, height - margin - sm.getDescent(), DIM);
        }

        List<String> message = message(frame, options.prompts());
        g.setFont(font);
        // High in the view: the camera keeps the ship and payload near the middle.
        int y = height / 5;
        if (!message.isEmpty()) {
            int boxW = 0;
            for (String line : message) {
                boxW = Math.max(boxW, fm.stringWidth(line));
            }
            g.setColor(BOX);
            g.fillRoundRect((width - boxW) / 2 - margin, y - fm.getAscent() - margin / 2, boxW + 2 * margin,
                    message.size() * fm.getHeight() + margin, margin, margin);
        }
        for (String line : message) {
            shadowed(g, line, (width - fm.stringWidth(line)) / 2, y, frame.phase() == Phase.CRASHED ? ALERT : MESSAGE);
            y += fm.getHeight();
        }
        if (!frame.interlude().isEmpty()) {
            paintInterlude(g, width, height, frame.interlude(), small, margin);
        }
    }

    /** The lines of the central message for a player: what happened and what to press. */
    static List<String> message(ViewFrame frame) {
        return message(frame, true);
    }

    /**
     * The lines of the central message for this frame; empty when there is nothing to say. Without
     * {@code prompts} (the viewer, where nobody plays) only what happened is said, never what to press.
     */
    static List<String> message(ViewFrame frame, boolean prompts) {
        return switch (frame.phase()) {
            case CRASHED -> prompts ? List.of("Crashed!", "Press any key to try again") : List.of("Crashed!");
            case WON -> List.of("Level complete!",
                    "Fuel used " + String.format(Locale.ROOT, "%.1f", frame.levelFuel()) + " N\u00b7s");
            case COMPLETE -> List.of("Game complete!",
                    "Total fuel used " + String.format(Locale.ROOT, "%.1f", frame.totalFuel()) + " N\u00b7s");
            case PLAYING -> {
                if (!prompts) {
                    yield List.of();
                }
                if (frame.shipFrozen()) {
                    yield List.of("Arrow keys or W A D to fly");
                }
                yield frame.towInRange() ? List.of("Tow in range: press Space") : List.of();
            }
        };
    }

    private static void paintInterlude(Graphics2D g, int width, int height, List<String> lines, Font font, int margin) {
        g.setFont(font.deriveFont(Font.ITALIC));
        FontMetrics fm = g.getFontMetrics();
        int maxWidth = width - 6 * margin;
        List<String> wrapped = new ArrayList<>();
        for (String line : lines) {
            wrap(line, fm, maxWidth, wrapped);
        }
        int boxH = wrapped.size() * fm.getHeight() + 2 * margin;
        int boxW = 0;
        for (String line : wrapped) {
            boxW = Math.max(boxW, fm.stringWidth(line));
        }
        boxW += 2 * margin;
        int x = (width - boxW) / 2;
        int y = height - boxH - 3 * margin;
        g.setColor(BOX);
        g.fillRoundRect(x, y, boxW, boxH, margin, margin);
        int ty = y + margin + fm.getAscent();
        for (String line : wrapped) {
            g.setColor(TEXT);
            g.drawString(line, x + margin, ty);
            ty += fm.getHeight();
        }
    }

    /** Greedy word wrap of {@code text} into lines at most {@code maxWidth} pixels wide. */
    static void wrap(String text, FontMetrics fm, int maxWidth, List<String> out) {
        StringBuilder line = new StringBuilder();
        for (String word : text.split(" ")) {
            String candidate = line.length() == 0 ? word : line + " " + word;
            if (line.length() > 0 && fm.stringWidth(candidate) > maxWidth) {
                out.add(line.toString());
                line.setLength(0);
                line.append(word);
            } else {
                line.setLength(0);
                line.append(candidate);
            }
        }
        out.add(line.toString());
    }

    private static void shadowed(Graphics2D g, String text, int x, int y, Color colour) {
        g.setColor(Color.BLACK);
        g.drawString(text, x + 1, y + 1);
        g.setColor(colour);
        g.drawString(text, x, y);
    }
}
