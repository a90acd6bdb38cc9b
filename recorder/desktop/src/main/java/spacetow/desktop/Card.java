package spacetow.desktop;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.util.List;

/**
 * A translucent panel of text over the game view: a heading, then rows of two columns (a key and
 * what it does, or a label and a value; a row with an empty right column is a line of text).
 * Where it sits is chosen so that it does not hide what the player needs to see: the pause banner
 * and the keys stay clear of the middle of the view, where the camera keeps the ship.
 *
 * @param heading the first line, larger; empty for none
 * @param rows the lines under it
 * @param place where in the view the panel sits
 */
record Card(String heading, List<Row> rows, Place place) implements Overlay {
    /** One line: {@code left} in the accent colour, {@code right} beside it. */
    record Row(String left, String right) {
        static Row text(String line) {
            return new Row(line, "");
        }
    }

    /** Where a card sits in the view. */
    enum Place {
        /** In the middle (title screen, outcome): nothing else to watch. */
        CENTRE,
        /** Along the top edge, full width, short (the pause banner). */
        TOP,
        /** At the left edge, vertically centred (the keys while playing). */
        LEFT
    }

    private static final Color BOX = new Color(8, 10, 20, 200);
    private static final Color BORDER = new Color(0x6f7a90);
    private static final Color HEADING = new Color(0xffd860);
    private static final Color KEY = new Color(0x8fd0ff);
    private static final Color TEXT = new Color(0xf0f0f0);

    Card {
        rows = List.copyOf(rows);
    }

    @Override
    public void paint(Graphics2D g, int width, int height) {
        float size = Math.max(9.0f, height / 30.0f);
        Font headingFont = new Font(Font.SANS_SERIF, Font.BOLD, Math.round(size * 1.3f));
        Font font = new Font(Font.SANS_SERIF, Font.PLAIN, Math.round(size));
        Font keyFont = font.deriveFont(Font.BOLD);
        FontMetrics hm = g.getFontMetrics(headingFont);
        FontMetrics fm = g.getFontMetrics(font);
        FontMetrics km = g.getFontMetrics(keyFont);
        int pad = Math.round(size * 0.8f);
        int gap = Math.round(size * 0.9f);
        int leftWidth = 0;
        int rightWidth = 0;
        for (Row row : rows) {
            if (row.right().isEmpty()) {
                rightWidth = Math.max(rightWidth, fm.stringWidth(row.left()) - leftWidth - gap);
            } else {
                leftWidth = Math.max(leftWidth, km.stringWidth(row.left()));
                rightWidth = Math.max(rightWidth, fm.stringWidth(row.right()));
            }
        }
        int textWidth = Math.max(hm.stringWidth(heading), leftWidth + gap + rightWidth);
        int boxW = textWidth + 2 * pad;
        int boxH = 2 * pad + (heading.isEmpty() ? 0 : hm.getHeight() + pad / 2) + rows.size() * fm.getHeight();
        int x;
        int y;
        switch (place) {
            case TOP -> {
                x = (width - boxW) / 2;
                y = pad;
            }
            case LEFT -> {
                x = pad;
                y = (height - boxH) / 2;
            }
            default -> {
                x = (width - boxW) / 2;
                y = (height - boxH) / 2;
            }
        }
        g.setColor(BOX);
        g.fillRoundRect(x, y, boxW, boxH, pad, pad);
        g.setColor(BORDER);
        g.drawRoundRect(x, y, boxW, boxH, pad, pad);
        int ty = y + pad;
        if (!heading.isEmpty()) {
            g.setFont(headingFont);
            g.setColor(HEADING);
            g.drawString(heading, x + (boxW - hm.stringWidth(heading)) / 2, ty + hm.getAscent());
            ty += hm.getHeight() + pad / 2;
        }
        for (Row row : rows) {
            if (row.right().isEmpty()) {
                g.setFont(font);
                g.setColor(TEXT);
                g.drawString(row.left(), x + pad, ty + fm.getAscent());
            } else {
                g.setFont(keyFont);
                g.setColor(KEY);
                g.drawString(row.left(), x + pad, ty + fm.getAscent());
                g.setFont(font);
                g.setColor(TEXT);
                g.drawString(row.right(), x + pad + leftWidth + gap, ty + fm.getAscent());
            }
            ty += fm.getHeight();
        }
    }
}
