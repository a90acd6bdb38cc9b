/**
 * Debug drawing without a toolkit: the {@link crappy.draw.DebugDraw} primitives and layer toggles,
 * the {@link crappy.draw.ScreenTransform} from world to screen, the {@link crappy.draw.Palette} and
 * the {@link crappy.draw.SnapshotPainter} that draws an immutable world snapshot through them. The
 * AWT implementations live with the desktop front end, so the engine needs no windowing code.
 */
package crappy.draw;
