package spacetow.desktop;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.GradientPaint;
import java.awt.Graphics2D;
import java.awt.Image;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

/**
 * The window icon, drawn in code at several sizes: the ship tilted up and to the right, towing the
 * orange payload on its rope, against a night-sky tile.
 */
final class GameIcon {
    private static final int[] SIZES = {16, 24, 32, 48, 64, 128};

    private GameIcon() {
    }

    /** The icon at every size a window manager may ask for. */
    static List<Image> images() {
        List<Image> images = new ArrayList<>();
        for (int size : SIZES) {
            images.add(image(size));
        }
        return images;
    }

    /** The icon drawn on a {@code size × size} transparent image. */
    static BufferedImage image(int size) {
        BufferedImage image = new BufferedImage(size, size, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = image.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.scale(size / 64.0, size / 64.0);
            g.setPaint(new GradientPaint(0, 0, new Color(0x0b1030), 0, 64, new Color(0x2a1848)));
            g.fillRoundRect(0, 0, 64, 64, 14, 14);
            g.setColor(new Color(0xfff4c0));
            g.fillRect(9, 11, 2, 2);
            g.fillRect(50, 8, 2, 2);
            g.fillRect(44, 50, 2, 2);
            g.setStroke(new BasicStroke(2.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.setColor(new Color(0xffd040));
            g.draw(new Line2D.Double(32, 34, 18, 47));
            g.setColor(new Color(0xe0902c));
            g.fill(new Ellipse2D.Double(10, 42, 14, 14));
            g.setColor(new Color(0x7a4a10));
            g.draw(new Ellipse2D.Double(10, 42, 14, 14));
            Path2D.Double ship = new Path2D.Double();
            ship.moveTo(46, 10);
            ship.lineTo(42, 38);
            ship.lineTo(36, 30);
            ship.lineTo(24, 30);
            ship.closePath();
            g.setColor(new Color(0xd6dce6));
            g.fill(ship);
            g.setColor(new Color(0x5f708a));
            g.setStroke(new BasicStroke(2.0f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.draw(ship);
        } finally {
            g.dispose();
        }
        return image;
    }
}
