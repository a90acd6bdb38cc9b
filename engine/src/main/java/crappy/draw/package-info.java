/**
 * Debug drawing (the seed's I_CrappilyDrawStuff): the {@link crappy.draw.DebugDraw} primitives and
 * layer toggles, the {@link crappy.draw.ScreenTransform} from world to screen, the
 * {@link crappy.draw.SnapshotPainter} that draws an immutable world snapshot through them, and a
 * headless {@link crappy.draw.ImageDebugDraw} that renders to a BufferedImage and PNG.
 */
package crappy.draw;
