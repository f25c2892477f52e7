package org.opencv.test.subpix;

import org.opencv.core.Core;
import org.opencv.core.CvException;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.MatOfDouble;
import org.opencv.core.MatOfPoint2f;
import org.opencv.core.MatOfPoint3f;
import org.opencv.core.Point;
import org.opencv.core.Point3;
import org.opencv.core.Rect;
import org.opencv.core.Size;
import org.opencv.core.TermCriteria;
import org.opencv.imgproc.Imgproc;
import org.opencv.subpix.CornerModelParams;
import org.opencv.subpix.Subpix;
import org.opencv.test.OpenCVTestCase;

// The module through OpenCV's Java bindings (the generated class Subpix): a rendered board's
// corners refined from starts 0.6 px off, against the truth and against Imgproc.cornerSubPix.
public class SubpixTest extends OpenCVTestCase {

    private static final int SQ_X = 10, SQ_Y = 7;
    private Mat K, rvec, tvec, image;
    private Point[] truth;
    private MatOfPoint2f start;
    private final TermCriteria crit = new TermCriteria(TermCriteria.EPS + TermCriteria.COUNT, 100, 1e-4);

    @Override
    protected void setUp() throws Exception {
        super.setUp();
        K = new Mat(3, 3, CvType.CV_64F);
        K.put(0, 0, 400, 0, 320, 0, 400, 240, 0, 0, 1);
        rvec = new MatOfDouble(0.12, -0.18, 0.06);
        tvec = new MatOfDouble(-5.0, -3.5, 12.0);
        Mat ideal = new Mat();
        Subpix.renderChessboard(ideal, new Rect(0, 0, 640, 480), K, new Mat(), rvec, tvec,
                                new Size(SQ_X, SQ_Y), 1.0, 40, 210, 1.0, 4);
        // Gaussian noise of 3 gray levels (seeded), rounded to 8 bits
        Mat noise = new Mat(ideal.size(), CvType.CV_32F);
        Core.setRNGSeed(12345);
        Core.randn(noise, 0, 3);
        Core.add(ideal, noise, ideal);
        image = new Mat();
        ideal.convertTo(image, CvType.CV_8U);
        Mat t = new Mat();
        Subpix.projectChessboardCorners(t, K, new Mat(), rvec, tvec, new Size(SQ_X, SQ_Y), 1.0);
        truth = new Point[t.rows()];
        Point[] s = new Point[t.rows()];
        for (int i = 0; i < t.rows(); i++) {
            double[] p = t.get(i, 0);
            truth[i] = new Point(p[0], p[1]);
            // starts on a ring of 0.6 px around the truth
            double a = 2.399 * i;
            s[i] = new Point(p[0] + 0.6 * Math.cos(a), p[1] + 0.6 * Math.sin(a));
        }
        start = new MatOfPoint2f(s);
    }

    private double rms(MatOfPoint2f c) {
        Point[] p = c.toArray();
        assertEquals(truth.length, p.length);
        double s = 0;
        for (int i = 0; i < p.length; i++)
            s += (p[i].x - truth[i].x) * (p[i].x - truth[i].x) + (p[i].y - truth[i].y) * (p[i].y - truth[i].y);
        return Math.sqrt(s / p.length);
    }

    public void testCornerSubPixModelBeatsCornerSubPix() {
        MatOfPoint2f model = new MatOfPoint2f(start.toArray());
        MatOfPoint2f gradient = new MatOfPoint2f(start.toArray());
        Subpix.cornerSubPixModel(image, model, new Size(5, 5), new Size(-1, -1), crit);
        Imgproc.cornerSubPix(image, gradient, new Size(5, 5), new Size(-1, -1), crit);
        double eModel = rms(model), eGradient = rms(gradient), eStart = rms(start);
        System.out.println(String.format("subpix Java: %d corners, RMS error: start %.4f px, cornerSubPix %.4f px, cornerSubPixModel %.4f px",
                                         truth.length, eStart, eGradient, eModel));
        assertTrue(eModel < 0.05);
        assertTrue(eModel < eGradient);
    }

    public void testResultsWeightsAndWeightedPose() {
        MatOfPoint2f c = new MatOfPoint2f(start.toArray());
        Mat results = new Mat();
        CornerModelParams params = new CornerModelParams();
        assertEquals(Subpix.CORNER_MODEL_EXACT, params.get_model());
        Subpix.cornerSubPixModelEx(image, c, new Size(5, 5), new Size(-1, -1), crit, results, params);
        assertEquals(truth.length, results.rows());
        assertEquals(Subpix.CORNER_RESULT_COLS, results.cols());
        for (int i = 0; i < results.rows(); i++)
            assertTrue(results.get(i, Subpix.CORNER_COL_STATUS)[0] < Subpix.CORNER_FAILED);
        Mat w = new Mat();
        Subpix.cornerWeights(results, w);
        assertEquals(truth.length, w.rows());
        Point3[] obj = new Point3[truth.length];
        for (int j = 0, k = 0; j < SQ_Y - 1; j++)
            for (int i = 0; i < SQ_X - 1; i++, k++)
                obj[k] = new Point3(i + 1, j + 1, 0);  // (the inner corners of a board of unit squares)
        Mat r = new Mat(), t = new Mat();
        assertTrue(Subpix.solvePnPWeighted(new MatOfPoint3f(obj), c, K, new Mat(), w, r, t));
        double[] tv = new double[3];
        for (int i = 0; i < 3; i++) tv[i] = t.get(i, 0)[0];
        assertEquals(-5.0, tv[0], 0.05);
        assertEquals(-3.5, tv[1], 0.05);
        assertEquals(12.0, tv[2], 0.1);
        // the pose's covariance, from the corners' covariances (a 6 x 6 matrix, positive diagonal)
        Mat cov = new Mat(truth.length, 4, CvType.CV_64F);
        for (int i = 0; i < truth.length; i++) {
            double xy = results.get(i, Subpix.CORNER_COL_COV_XY)[0];
            cov.put(i, 0, results.get(i, Subpix.CORNER_COL_COV_XX)[0], xy, xy, results.get(i, Subpix.CORNER_COL_COV_YY)[0]);
        }
        Mat r2 = new Mat(), t2 = new Mat(), C = new Mat();
        double[] factor = new double[1];
        assertTrue(Subpix.solvePnPWeightedEx(new MatOfPoint3f(obj), c, K, new Mat(), cov, r2, t2, C, factor));
        assertEquals(6, C.rows());
        assertEquals(6, C.cols());
        for (int i = 0; i < 6; i++) assertTrue(C.get(i, i)[0] > 0);
        assertTrue(factor[0] > 0);
        assertEquals(tv[2], t2.get(2, 0)[0], 0.1);
    }

    public void testBadInputThrows() {
        MatOfPoint2f c = new MatOfPoint2f(start.toArray());
        try {
            Subpix.cornerSubPixModel(image, c, new Size(1, 1), new Size(-1, -1), crit);
            fail("winSize (1, 1) accepted");
        } catch (CvException e) {
            assertTrue(e.getMessage().contains("winSize"));
        }
    }
}
